// Loading the core (wasm) and the motion database, with readable errors.
// Default database: synthesized in the page from these settings, unless a .mmrldb file is shipped.
// 2 minutes mirrored = 14400 frames: ~0.7 s to synthesize in the page; its .mmrldb would be 7.8 MB
// (4 minutes: 3.5 s and 15.6 MB, over the start-up and download budgets next to ort's 15 MB wasm).
export const DEFAULT_DATABASE = { seed: 1, minutes: 2, mirror: true };

import { fetchBytes } from './fetch_bytes.js';

// compressed: the build's gzipped mmrl.wasm (manifest.json), used with the default core only.
export async function loadCore(params, base, compressed = null) {
  const url = new URL(params.get('wasm') || 'wasm/mmrl.mjs', base);
  let createMmrl;
  try {
    ({ default: createMmrl } = await import(/* @vite-ignore */ url.href));
  } catch (e) {
    throw new Error(`the WebAssembly core ${url.pathname} could not be loaded (${e.message})`);
  }
  let wasmBinary;
  if (compressed && !params.get('wasm')) {
    try { wasmBinary = await fetchBytes(new URL(compressed, base)); } catch (e) { throw new Error(`the WebAssembly core ${compressed} could not be loaded (${e.message})`); }
  }
  try {
    // locateFile: the .wasm next to the .mjs, wherever the page is served from.
    return await createMmrl({ locateFile: (f) => new URL(f, url).href, ...(wasmBinary ? { wasmBinary } : {}) });
  } catch (e) {
    throw new Error(`the WebAssembly core failed to start (${String(e.message || e)})`);
  }
}

export async function loadDatabase(M, url, base) {
  if (url) {
    let bytes;
    try {
      bytes = await fetchBytes(new URL(url, base));
    } catch (e) {
      throw new Error(`the motion database ${url} could not be downloaded (${e.message})`);
    }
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
