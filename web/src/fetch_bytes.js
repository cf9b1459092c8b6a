// Fetches a file, gunzipping it in the page when its name ends in .gz (a plain static server sends
// the compressed bytes as they are: the build ships the big binaries gzipped, issue 18's budget).
export async function fetchBytes(url) {
  const res = await fetch(url);
  if (!res.ok) throw new Error(`HTTP ${res.status}`);
  if (!String(url).endsWith('.gz')) return new Uint8Array(await res.arrayBuffer());
  return new Uint8Array(await new Response(res.body.pipeThrough(new DecompressionStream('gzip'))).arrayBuffer());
}
