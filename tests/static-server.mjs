// Serves a built app (dist/) on 127.0.0.1 below a sub-path, as a course site would, and knows
// the Chromium flags that work here: shared by the end-to-end harness and the screenshot script.
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';
import path from 'node:path';

/** Chromium flags that work as root with this machine's closed network (docs/toolchain.md). */
export const chromiumArgs = [
  '--headless=new', '--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  '--no-first-run', '--disable-quic',
];

const mimeTypes = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript', '.mjs': 'text/javascript',
  '.wasm': 'application/wasm', '.css': 'text/css', '.json': 'application/json',
  '.png': 'image/png', '.svg': 'image/svg+xml', '.ico': 'image/x-icon', '.txt': 'text/plain',
  '.webmanifest': 'application/manifest+json',
};

/**
 * Serves `distDir` below `subPath` on a free loopback port. Resolves to `{ server, base, serve }`:
 * `base` is the app's URL, and `serve(dir)` switches to another build at the same address (the
 * offline test's new version).
 */
export async function serveDist(distDir, subPath) {
  let root = distDir;
  const server = createServer(async (req, res) => {
    const url = new URL(req.url, 'http://127.0.0.1');
    if (!url.pathname.startsWith(subPath)) {
      res.writeHead(404).end('outside the app\'s sub-path');
      return;
    }
    const relative = decodeURIComponent(url.pathname.slice(subPath.length)) || 'index.html';
    const file = path.join(root, path.normalize(relative));
    if (!file.startsWith(root)) {
      res.writeHead(403).end();
      return;
    }
    try {
      const body = await readFile(file);
      res.writeHead(200, {
        'content-type': mimeTypes[path.extname(file)] ?? 'application/octet-stream',
        'cache-control': 'no-store',
      });
      res.end(body);
    } catch {
      res.writeHead(404).end('not found');
    }
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  const serve = (dir) => { root = dir; };
  return { server, serve, base: `http://127.0.0.1:${server.address().port}${subPath}` };
}
