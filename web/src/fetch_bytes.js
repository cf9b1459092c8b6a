// Fetches a file, gunzipping it when its name ends in .gz (a plain static server sends the compressed
// bytes as they are: the build ships the big binaries gzipped, issue 18's budget). Where Workers exist
// (the page) a .gz file is fetched and gunzipped in one (src/gunzip_worker.js), off the main thread.
let worker = null, nextId = 1;
const calls = new Map();

function gunzipper() {
  if (worker) return worker;
  worker = new Worker(new URL('./gunzip_worker.js', import.meta.url), { type: 'module' });
  worker.onmessage = ({ data: { id, buffer, error } }) => {
    const call = calls.get(id);
    calls.delete(id);
    if (error) call.reject(new Error(error)); else call.resolve(new Uint8Array(buffer));
  };
  worker.onerror = (e) => {
    e.preventDefault?.();
    for (const c of calls.values()) c.reject(new Error(`gunzip worker: ${e.message || 'failed to start'}`));
    calls.clear();
  };
  return worker;
}

export async function fetchBytes(url) {
  const gz = String(url).endsWith('.gz');
  if (gz && typeof Worker !== 'undefined' && typeof document !== 'undefined') {
    const id = nextId++;
    return new Promise((resolve, reject) => {
      calls.set(id, { resolve, reject });
      gunzipper().postMessage({ id, url: String(url) });
    });
  }
  const res = await fetch(url);
  if (!res.ok) throw new Error(`HTTP ${res.status}`);
  if (!gz) return new Uint8Array(await res.arrayBuffer());
  return new Uint8Array(await new Response(res.body.pipeThrough(new DecompressionStream('gzip'))).arrayBuffer());
}
