// Fetches a file, gunzipping it when its name ends in .gz (a plain static server sends the compressed
// bytes as they are: the build ships the big binaries gzipped, issue 18's budget). Where Workers exist
// (the page) a .gz file is fetched and gunzipped in one of its own (src/gunzip_worker.js), off the main
// thread, so onnxruntime's wasm and the database gunzip side by side while the main thread starts the core.
function inWorker(url) {
  const worker = new Worker(new URL('./gunzip_worker.js', import.meta.url), { type: 'module' });
  return new Promise((resolve, reject) => {
    worker.onmessage = ({ data: { buffer, error } }) => { if (error) reject(new Error(error)); else resolve(new Uint8Array(buffer)); };
    worker.onerror = (e) => { e.preventDefault?.(); reject(new Error(`gunzip worker: ${e.message || 'failed to start'}`)); };
    worker.postMessage({ url: String(url) });
  }).finally(() => worker.terminate());
}

export async function fetchBytes(url) {
  const gz = String(url).endsWith('.gz');
  if (gz && typeof Worker !== 'undefined' && typeof document !== 'undefined') return inWorker(url);
  const res = await fetch(url);
  if (!res.ok) throw new Error(`HTTP ${res.status}`);
  if (!gz) return new Uint8Array(await res.arrayBuffer());
  return new Uint8Array(await new Response(res.body.pipeThrough(new DecompressionStream('gzip'))).arrayBuffer());
}
