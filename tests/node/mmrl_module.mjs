// Loads the wasm build (build/wasm/mmrl.mjs + mmrl.wasm) under Node, and finds or makes the
// native fixtures the parity tests compare against.
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';
import { execFileSync } from 'node:child_process';
import { fileURLToPath, pathToFileURL } from 'node:url';

export const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const wasmDir = path.join(root, 'build/wasm');
export const nativeCli = path.join(root, 'build/native/mmrl');
export const fixturesDir = path.join(root, 'build/fixtures');

let modulePromise = null;

// Emscripten 3.1.6's ES-module glue still calls require()/__dirname on Node: provide them,
// and pass the wasm bytes so it never tries fetch().
export function loadMmrl() {
  if (!modulePromise) {
    modulePromise = (async () => {
      const js = path.join(wasmDir, 'mmrl.mjs');
      const wasm = path.join(wasmDir, 'mmrl.wasm');
      if (!fs.existsSync(js) || !fs.existsSync(wasm))
        throw new Error(`no wasm build at ${wasmDir}: run scripts/build-wasm.sh (npm run build:wasm)`);
      globalThis.require ??= createRequire(import.meta.url);
      globalThis.__dirname ??= wasmDir;
      const { default: createMmrl } = await import(pathToFileURL(js).href);
      return createMmrl({ wasmBinary: fs.readFileSync(wasm) });
    })();
  }
  return modulePromise;
}

// A fixture written by the native CLI; (re)made when missing or older than the CLI binary.
export function nativeFixture(name, args) {
  const file = path.join(fixturesDir, name);
  const cliTime = fs.existsSync(nativeCli) ? fs.statSync(nativeCli).mtimeMs : 0;
  const stale = !fs.existsSync(file) || (cliTime && fs.statSync(file).mtimeMs < cliTime);
  if (stale) {
    if (!cliTime) throw new Error(`${file} is missing and there is no native CLI at ${nativeCli} to make it (scripts/build-native.sh)`);
    fs.mkdirSync(fixturesDir, { recursive: true });
    execFileSync(nativeCli, args(file), { stdio: ['ignore', 'ignore', 'inherit'] });
  }
  return file;
}

export function coreFixture() {
  const file = nativeFixture('core.json', (out) => ['fixture', '--out', out]);
  const json = JSON.parse(fs.readFileSync(file, 'utf8'));
  json.dbBytes = new Uint8Array(fs.readFileSync(path.join(path.dirname(file), json.db_file)));
  return json;
}

// |a - b| <= tol * max(1, |b|): absolute near zero, relative for large values.
export function maxError(actual, expected) {
  if (actual.length !== expected.length) throw new Error(`length ${actual.length} != ${expected.length}`);
  let worst = 0;
  for (let i = 0; i < expected.length; ++i) {
    const e = Math.abs(actual[i] - expected[i]) / Math.max(1, Math.abs(expected[i]));
    if (!(e <= worst)) worst = Number.isNaN(e) ? Infinity : e;
  }
  return worst;
}
