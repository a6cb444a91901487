// The release bundle a learner downloads: wasm, js and css, gzipped, within 300 KB.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readdir, readFile } from 'node:fs/promises';
import path from 'node:path';
import { gzipSync } from 'node:zlib';
import { distDir } from '../harness.mjs';

const budgetBytes = 300 * 1024;

test('the release bundle is 300 KB or less gzipped', async () => {
  const files = (await readdir(distDir)).filter((f) => /\.(wasm|js|css)$/.test(f));
  assert.ok(files.some((f) => f.endsWith('.wasm')), `no wasm in ${distDir}: ${files}`);
  let total = 0;
  const sizes = [];
  for (const file of files) {
    const raw = await readFile(path.join(distDir, file));
    const gzipped = gzipSync(raw, { level: 9 }).length;
    total += gzipped;
    sizes.push(`${file}: ${(raw.length / 1024).toFixed(1)} KB raw, ${(gzipped / 1024).toFixed(1)} KB gzipped`);
  }
  console.log(`[perf] bundle: ${(total / 1024).toFixed(1)} KB gzipped\n  ${sizes.join('\n  ')}`);
  assert.ok(total <= budgetBytes, `bundle is ${(total / 1024).toFixed(1)} KB gzipped, over 300 KB`);
});
