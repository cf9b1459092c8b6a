// Downloads and gunzips one file off the page's main thread (src/fetch_bytes.js): DecompressionStream
// inflates on the thread that reads it, and start-up's main thread has the core and the database to
// start meanwhile. The bytes come back transferred, not copied.
self.onmessage = async ({ data: { url } }) => {
  try {
    const res = await fetch(url);
    if (!res.ok) throw new Error(`HTTP ${res.status}`);
    const buffer = await new Response(res.body.pipeThrough(new DecompressionStream('gzip'))).arrayBuffer();
    self.postMessage({ buffer }, [buffer]);
  } catch (e) {
    self.postMessage({ error: String(e?.message || e) });
  }
};
