#!/usr/bin/env node
// Static file server for dist/ (no dependencies). `node scripts/serve.mjs [dir] [--port N]`.
// Also imported by the browser tests: startServer({ root, port: 0, routes }) -> { url, close }.
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const TYPES = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript', '.mjs': 'text/javascript',
  '.css': 'text/css', '.json': 'application/json', '.wasm': 'application/wasm',
  '.png': 'image/png', '.svg': 'image/svg+xml', '.ico': 'image/x-icon',
  '.onnx': 'application/octet-stream', '.mmrldb': 'application/octet-stream',
};

// routes: { '/url/path': Buffer | string } served before the files (tests inject broken files).
// served: [url path, bytes] of every file sent (what a first visit downloads, workers' requests included).
export function startServer({ root, port = 8080, host = '127.0.0.1', routes = {} } = {}) {
  const base = path.resolve(root);
  const served = [];
  const server = http.createServer((req, res) => {
    const urlPath = decodeURIComponent(new URL(req.url, 'http://x').pathname);
    if (Object.hasOwn(routes, urlPath)) {
      const ext = path.extname(urlPath);
      res.writeHead(200, { 'Content-Type': TYPES[ext] || 'application/octet-stream' });
      res.end(routes[urlPath]);
      served.push([urlPath, Buffer.byteLength(routes[urlPath])]);
      return;
    }
    let file = path.join(base, urlPath);
    if (!file.startsWith(base)) { res.writeHead(403).end('forbidden'); return; }  // no ../ escapes
    if (urlPath.endsWith('/')) file = path.join(file, 'index.html');
    fs.stat(file, (err, st) => {
      if (err || !st.isFile()) { res.writeHead(404, { 'Content-Type': 'text/plain' }).end('not found'); return; }
      res.writeHead(200, {
        'Content-Type': TYPES[path.extname(file)] || 'application/octet-stream',
        'Content-Length': st.size, 'Cache-Control': 'no-cache',
      });
      fs.createReadStream(file).pipe(res);
      served.push([urlPath, st.size]);
    });
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(port, host, () => {
      const { port: p } = server.address();
      resolve({ url: `http://${host === '0.0.0.0' ? 'localhost' : host}:${p}/`, port: p, served,
        close: () => new Promise((r) => { server.closeAllConnections?.(); server.close(r); }) });
    });
  });
}

if (process.argv[1] && fileURLToPath(import.meta.url) === path.resolve(process.argv[1])) {
  const args = process.argv.slice(2);
  const portIdx = args.indexOf('--port');
  const port = portIdx >= 0 ? Number(args[portIdx + 1]) : Number(process.env.PORT || 8080);
  const dirArg = args.find((a, i) => !a.startsWith('--') && (portIdx < 0 || i !== portIdx + 1));
  const root = dirArg || path.join(path.dirname(fileURLToPath(import.meta.url)), '..', 'dist');
  if (!fs.existsSync(path.join(root, 'index.html'))) {
    console.error(`serve: ${root}/index.html not found — run \`npm run build:web\` first`);
    process.exit(1);
  }
  const { url } = await startServer({ root, port });
  console.log(`mmrl demo: serving ${path.resolve(root)} at ${url.replace('127.0.0.1', 'localhost')}`);
}
