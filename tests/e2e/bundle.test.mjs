// What a learner downloads, gzipped with node's zlib at level 9. The first lesson's download
// (the page's wasm, js and css, the scripts wasm-bindgen adds as snippets) stays within
// 300 KB; the training worker (icepole-worker*: its wasm and js, and worker-start.js) is not
// part of it, since the page loads it on first use. Everything the page can load (both
// bundles, index.html, the lesson prose in content/) stays within 600 KB.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readdir, readFile } from 'node:fs/promises';
import path from 'node:path';
import { gzipSync } from 'node:zlib';
import { distDir } from '../harness.mjs';

const KB = 1024;
const firstDownloadBudget = 300 * KB;
const wholeAppBudget = 600 * KB;

/** Every file below `dir`, as paths relative to it. */
async function filesUnder(dir, prefix = '') {
  const out = [];
  for (const entry of await readdir(path.join(dir, prefix), { withFileTypes: true })) {
    const relative = path.join(prefix, entry.name);
    if (entry.isDirectory()) out.push(...await filesUnder(dir, relative));
    else out.push(relative);
  }
  return out;
}

async function gzipped(files) {
  const sizes = [];
  let total = 0;
  for (const file of files) {
    const raw = await readFile(path.join(distDir, file));
    const gz = gzipSync(raw, { level: 9 }).length;
    total += gz;
    sizes.push({ file, raw: raw.length, gz });
  }
  return { total, sizes };
}

const kb = (bytes) => `${(bytes / KB).toFixed(1)} KB`;
const isWorker = (file) => /^(icepole-worker|worker-start\.js)/.test(path.basename(file));
const isCode = (file) => /\.(wasm|js|css)$/.test(file);

const all = await filesUnder(distDir);
const firstDownload = all.filter((f) => isCode(f) && !isWorker(f)
  && (!f.includes(path.sep) || f.startsWith(`snippets${path.sep}`)));
const worker = all.filter(isWorker);

test('the first lesson\'s download is 300 KB or less gzipped, the worker not in it', async () => {
  assert.ok(firstDownload.some((f) => f.endsWith('.wasm')), `no wasm in ${distDir}: ${all}`);
  assert.ok(worker.some((f) => f.endsWith('_bg.wasm')), `no worker wasm in ${distDir}: ${all}`);
  const { total, sizes } = await gzipped(firstDownload);
  const w = await gzipped(worker);
  const lines = (list) => list.map((s) => `${s.file}: ${kb(s.raw)} raw, ${kb(s.gz)} gzipped`).join('\n  ');
  console.log(`[perf] bundle (first download): ${kb(total)} gzipped\n  ${lines(sizes)}`);
  console.log(`[perf] worker bundle (loaded on first use): ${kb(w.total)} gzipped\n  ${lines(w.sizes)}`);
  assert.ok(total <= firstDownloadBudget, `the first download is ${kb(total)} gzipped, over 300 KB`);
});

test('everything the page can load is 600 KB or less gzipped', async () => {
  const { total } = await gzipped(all);
  const content = await gzipped(all.filter((f) => f.startsWith(`content${path.sep}`)));
  console.log(`[perf] whole app (${all.length} files, content/ ${kb(content.total)} of it): ${kb(total)} gzipped`);
  assert.ok(content.total > 0, 'the lesson prose is in dist/content');
  assert.ok(total <= wholeAppBudget, `the whole app is ${kb(total)} gzipped, over 600 KB`);
});
