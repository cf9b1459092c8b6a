// `npm run build:web`: the page (root web/) into dist/, plus the files it loads at run time, all local:
// the mmrl wasm core (build/wasm) and manifest.json naming the policies and database that exist in
// web/public (so the page never requests a missing file). onnxruntime-web's own .mjs/.wasm are emitted
// as assets by src/policy.js (`?url` imports), its "extern wasm" build keeps them out of the JS bundle.
import { defineConfig, defaultClientConditions } from 'vite';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const webDir = path.dirname(fileURLToPath(import.meta.url));
const repo = path.resolve(webDir, '..');
const outDir = path.join(repo, 'dist');
const WASM_FILES = ['mmrl.mjs', 'mmrl.wasm'];

function copyRuntimeFiles() {
  return {
    name: 'mmrl-runtime-files',
    apply: 'build',
    closeBundle() {
      const wasmDir = process.env.MMRL_WASM_DIR || path.join(repo, 'build', 'wasm');
      const missing = WASM_FILES.filter((f) => !fs.existsSync(path.join(wasmDir, f)));
      if (missing.length) {
        // The page shows a readable error in that case; say it loudly here too.
        this.warn(`no ${missing.join(', ')} in ${wasmDir}: run \`npm run build:wasm\` first (the page will show an error)`);
      } else {
        fs.mkdirSync(path.join(outDir, 'wasm'), { recursive: true });
        for (const f of WASM_FILES) fs.copyFileSync(path.join(wasmDir, f), path.join(outDir, 'wasm', f));
      }

      const pub = path.join(webDir, 'public');
      const manifest = { policies: {}, database: null };
      for (const task of ['plane', 'obstacles']) {
        if (fs.existsSync(path.join(pub, 'policies', `${task}.onnx`))) manifest.policies[task] = `policies/${task}.onnx`;
      }
      if (fs.existsSync(path.join(pub, 'data', 'default.mmrldb'))) manifest.database = 'data/default.mmrldb';
      fs.writeFileSync(path.join(outDir, 'manifest.json'), JSON.stringify(manifest, null, 2) + '\n');
    },
  };
}

export default defineConfig({
  root: webDir,
  base: './',                 // works from any static server path
  publicDir: path.join(webDir, 'public'),
  build: { outDir, emptyOutDir: true, target: 'es2022', chunkSizeWarningLimit: 1500, assetsInlineLimit: 0 },
  resolve: { conditions: ['onnxruntime-web-use-extern-wasm', ...defaultClientConditions] },
  plugins: [copyRuntimeFiles()],
});
