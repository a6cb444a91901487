// The downloads' budgets: what the first lesson needs (the page, its main bundle, the scripts
// wasm-bindgen adds to it as snippets, its styles and the opening lesson's text) within 300 KB
// gzipped, and the whole app (every file the page can load: the second bundle, every lesson's
// text, the Python templates) within 600 KB. A training worker (worker-start.js) runs the second
// bundle's wasm, so it adds no wasm of its own, and loads on first use, not with the page.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readdir, readFile } from 'node:fs/promises';
import path from 'node:path';
import { gzipSync } from 'node:zlib';
import { distDir } from '../harness.mjs';

const KB = 1024;

/** Every file below `dir`, as paths relative to it. */
async function files(dir, prefix = '') {
  const out = [];
  for (const entry of await readdir(path.join(dir, prefix), { withFileTypes: true })) {
    const relative = path.join(prefix, entry.name);
    if (entry.isDirectory()) out.push(...await files(dir, relative));
    else out.push(relative);
  }
  return out;
}

const gzipped = async (file) => gzipSync(await readFile(path.join(distDir, file)), { level: 9 }).length;
const kb = (bytes) => `${(bytes / KB).toFixed(1)} KB`;
const isWorker = (file) => /^(icepole-more|worker-start\.js)/.test(path.basename(file));

async function total(list, lines) {
  let sum = 0;
  for (const file of list) {
    const size = await gzipped(file);
    sum += size;
    lines?.push(`${file}: ${kb(size)} gzipped`);
  }
  return sum;
}

test('the first lesson needs 300 KB or less gzipped, the whole app 600 KB or less', async () => {
  const all = await files(distDir);
  const html = (await readFile(path.join(distDir, 'index.html'))).toString();
  // The page names its main bundle and styles; the opening lesson (the MDP) fetches its text.
  const named = all.filter((f) => /\.(wasm|js|css)$/.test(f)
    && (html.includes(f) || html.includes(path.basename(f).replace('_bg.wasm', ''))));
  assert.ok(named.some((f) => f.endsWith('.wasm')), `index.html names no wasm: ${named}`);
  assert.ok(!named.some(isWorker), 'neither the second bundle nor a worker may load with the page');
  const snippets = all.filter((f) => f.startsWith(`snippets${path.sep}`));
  const first = [...new Set(['index.html', ...named, ...snippets,
    ...all.filter((f) => f.startsWith(path.join('content', 'mdp')))])];
  const lines = [];
  const firstTotal = await total(first, lines);
  const worker = all.filter(isWorker);
  const start = (await readFile(path.join(distDir, 'worker-start.js'))).toString();
  assert.match(start, /from '\.\/icepole-more\.js'/, 'a worker runs the second bundle');
  const workerLines = [];
  const workerTotal = await total(worker, workerLines);
  const appTotal = await total(all);
  console.log(`[perf] first lesson's download: ${kb(firstTotal)} gzipped\n  ${lines.join('\n  ')}`);
  console.log(`[perf] second bundle and worker start (loaded on first use): ${kb(workerTotal)} gzipped\n  ${workerLines.join('\n  ')}`);
  console.log(`[perf] whole app: ${kb(appTotal)} gzipped over ${all.length} files`);
  assert.ok(firstTotal <= 300 * KB, `the first lesson's download is ${kb(firstTotal)} gzipped, over 300 KB`);
  assert.ok(appTotal <= 600 * KB, `the whole app is ${kb(appTotal)} gzipped, over 600 KB`);
});
