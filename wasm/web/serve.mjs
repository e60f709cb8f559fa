// `npm run serve`: serves dist/ on http://127.0.0.1:8080/ (PORT and HOST override; PORT=0 picks
// a free port). Any static server will do; this one only adds the `application/wasm` type that
// streaming compilation wants, and needs nothing but Node.

import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.json': 'application/json',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
};

/** Starts a static server of `root`; resolves to the server once it listens. */
export function serve(root, { port = 8080, host = '127.0.0.1' } = {}) {
  const base = path.resolve(root);
  const server = http.createServer((req, res) => {
    const url = new URL(req.url, 'http://localhost');
    let file = path.normalize(path.join(base, decodeURIComponent(url.pathname)));
    if (!file.startsWith(base)) {
      res.writeHead(403).end('forbidden');
      return;
    }
    if (fs.existsSync(file) && fs.statSync(file).isDirectory()) file = path.join(file, 'index.html');
    fs.readFile(file, (err, body) => {
      if (err) {
        res.writeHead(404, { 'content-type': 'text/plain' }).end('not found');
        return;
      }
      res.writeHead(200, { 'content-type': TYPES[path.extname(file)] ?? 'application/octet-stream', 'cache-control': 'no-cache' });
      res.end(body);
    });
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(port, host, () => resolve(server));
  });
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const web = path.dirname(fileURLToPath(import.meta.url));
  const dist = path.join(web, 'dist');
  if (!fs.existsSync(path.join(dist, 'index.html'))) {
    console.error('dist/ is not built: run `npm run build` first');
    process.exit(1);
  }
  const server = await serve(dist, { port: Number(process.env.PORT ?? 8080), host: process.env.HOST ?? '127.0.0.1' });
  const { address, port } = server.address();
  console.log(`serving ${dist} on http://${address}:${port}/ (Ctrl-C stops)`);
}
