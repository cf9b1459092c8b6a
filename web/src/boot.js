// Loading the core (wasm) and the motion database, with readable errors.
// Default database: synthesized in the page from these settings, unless a .mmrldb file is shipped.
// 2 minutes mirrored = 14400 frames: ~0.7 s to synthesize in the page; its .mmrldb would be 7.8 MB
// (4 minutes: 3.5 s and 15.6 MB, over the start-up and download budgets next to ort's 15 MB wasm).
export const DEFAULT_DATABASE = { seed: 1, minutes: 2, mirror: true };

import { fetchBytes } from './fetch_bytes.js';

// Compiles a gzipped wasm file as it downloads and gunzips (no whole-file copy before compiling).
async function compileGzipped(url) {
  const res = await fetch(url);
  if (!res.ok) throw new Error(`HTTP ${res.status}`);
  const wasm = new Response(res.body.pipeThrough(new DecompressionStream('gzip')), { headers: { 'Content-Type': 'application/wasm' } });
  return WebAssembly.compileStreaming(wasm);
}

// Starts the emscripten module from a compiled WebAssembly.Module (the page's and the crowd worker's).
export function instantiateWith(createMmrl, wasmModule, options) {
  let fail;
  const failed = new Promise((resolve, reject) => { fail = reject; });
  const instantiateWasm = (imports, receive) => {
    WebAssembly.instantiate(wasmModule, imports).then((instance) => receive(instance, wasmModule), fail);
    return {};
  };
  return Promise.race([createMmrl({ ...options, instantiateWasm }), failed]);
}

// compressed: the build's gzipped mmrl.wasm (manifest.json), used with the default core only. The
// module's script and its wasm download together; the wasm compiles while it arrives. The module keeps
// mjsUrl and wasmModule: the crowd worker starts the same core from them.
export async function loadCore(params, base, compressed = null) {
  const url = new URL(params.get('wasm') || 'wasm/mmrl.mjs', base);
  const useCompressed = compressed && !params.get('wasm');
  const compiling = useCompressed ? compileGzipped(new URL(compressed, base)) : null;
  compiling?.catch(() => { /* reported below */ });
  let createMmrl;
  try {
    ({ default: createMmrl } = await import(/* @vite-ignore */ url.href));
    performance.mark('mmrl:core-script');
  } catch (e) {
    throw new Error(`the WebAssembly core ${url.pathname} could not be loaded (${e.message})`);
  }
  let wasmModule = null;
  if (compiling) {
    try { wasmModule = await compiling; performance.mark('mmrl:core-compiled'); } catch (e) { throw new Error(`the WebAssembly core ${compressed} could not be loaded (${e.message})`); }
  }
  // locateFile: the .wasm next to the .mjs, wherever the page is served from.
  const options = { locateFile: (f) => new URL(f, url).href };
  let M;
  try {
    M = await (wasmModule ? instantiateWith(createMmrl, wasmModule, options) : createMmrl(options));
  } catch (e) {
    throw new Error(`the WebAssembly core failed to start (${String(e.message || e)})`);
  }
  performance.mark('mmrl:core-started');
  M.mjsUrl = url.href;
  M.wasmModule = wasmModule;
  return M;
}

// The database file's bytes (gunzipped when .gz), with a readable error. Start-up begins it before the
// core is there: the download and gunzip need no wasm.
export async function downloadDatabase(url, base) {
  try {
    return await fetchBytes(new URL(url, base));
  } catch (e) {
    throw new Error(`the motion database ${url} could not be downloaded (${e.message})`);
  }
}

// download: the bytes' promise when the download was started earlier (downloadDatabase).
export async function loadDatabase(M, url, base, download = null) {
  if (url) {
    const bytes = await (download ?? downloadDatabase(url, base));
    try {
      return { db: M.Database.fromBytes(bytes), source: url };
    } catch (e) {
      throw new Error(`the motion database ${url} is not valid (${String(e.message || e)})`);
    }
  }
  return synthesizeDefault(M);
}

export function synthesizeDefault(M) {
  const { seed, minutes, mirror } = DEFAULT_DATABASE;
  return { db: M.Database.synthesize(seed, minutes, mirror), source: `synthesized(${seed}, ${minutes} min${mirror ? ', mirrored' : ''})` };
}
