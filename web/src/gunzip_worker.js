// Downloads and gunzips one file off the page's main thread (src/fetch_bytes.js): DecompressionStream
// inflates on the thread that reads it, and start-up's main thread has the core and the database to
// start meanwhile. Here fetchBytes takes its in-thread path (a worker has no document); the bytes come
// back transferred, not copied.
import { fetchBytes } from './fetch_bytes.js';

self.onmessage = async ({ data: { url } }) => {
  try {
    const { buffer } = await fetchBytes(url);
    self.postMessage({ buffer }, [buffer]);
  } catch (e) {
    self.postMessage({ error: String(e?.message || e) });
  }
};
