// `npm run build:web`: the page (root web/) into dist/, plus the files it loads at run time, all local:
// the mmrl wasm core (build/wasm) and manifest.json naming the policies and database that exist in
// web/public (so the page never requests a missing file). onnxruntime-web's own .mjs/.wasm are emitted
// as assets by src/policy.js (`?url` imports), its "extern wasm" build keeps them out of the JS bundle.
// The big binaries ship gzipped and are gunzipped in the page (a plain static server sends them as
// they are): onnxruntime's wasm, the core's wasm and the databases; the uncompressed copies are left
// out of dist/. The synthesized set is the default data set; the others (CMU) load when picked.
import { defineConfig, defaultClientConditions } from 'vite';
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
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

      // Gzip `file` (in dist/) next to itself, drop the original, return the .gz path relative to dist/.
      const gzip = (file) => {
        const abs = path.join(outDir, file);
        fs.writeFileSync(`${abs}.gz`, zlib.gzipSync(fs.readFileSync(abs), { level: 9 }));
        fs.rmSync(abs);
        return `${file}.gz`;
      };
      const manifest = { policies: {}, policyFiles: {}, database: null, datasets: {}, compressed: {} };
      const ortWasm = fs.readdirSync(path.join(outDir, 'assets')).find((f) => /^ort-wasm.*\.wasm$/.test(f));
      if (ortWasm) manifest.compressed.ort = gzip(`assets/${ortWasm}`);
      if (!missing.length) manifest.compressed.core = gzip('wasm/mmrl.wasm');
      const policies = path.join(outDir, 'policies');
      for (const f of fs.existsSync(policies) ? fs.readdirSync(policies).sort() : []) {
        if (f.endsWith('.onnx')) manifest.policyFiles[f.replace(/\.onnx$/, '')] = `policies/${f}`;
      }
      // The default set runs policies/<task>.onnx; every set runs policies/<task>-<database id>.onnx.
      for (const task of ['plane', 'obstacles']) if (manifest.policyFiles[task]) manifest.policies[task] = manifest.policyFiles[task];
      const labels = { default: 'synthesized', cmu: 'CMU motion capture' };
      for (const name of ['default', 'cmu']) {
        if (!fs.existsSync(path.join(outDir, 'data', `${name}.mmrldb`))) continue;
        manifest.datasets[name] = { label: labels[name], database: gzip(`data/${name}.mmrldb`), genericPolicies: name === 'default' };
      }
      if (manifest.datasets.default) manifest.database = manifest.datasets.default.database;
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
  worker: { format: 'es' },   // the crowd's module worker (src/crowd_worker.js) imports ES modules
  plugins: [copyRuntimeFiles()],
});
