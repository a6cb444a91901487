// Strips wasm-bindgen's JavaScript glue, and our own JavaScript snippets, of their comments and
// indentation, after Trunk's build: 2.4 KB of the whole app gzipped. Trunk's own minifier cannot
// parse the glue (it gives up with a warning), and no other minifier is installed. So this
// changes only what cannot change the program: lines that are wholly a comment are dropped, and
// every line loses its leading whitespace. Either is safe only where no string or template
// literal spans lines, so a file with a line that ends inside one (an odd number of backticks, a
// trailing backslash) is left as it is, and so is any file whose result Node cannot parse as a
// module.
//
// Trunk's page preloads the first bundle's glue with a subresource-integrity hash: a stripped
// file's hash is replaced in the page given with --page.
//
// Usage: node scripts/strip-js-glue.mjs [--page index.html] <file.js>... Prints each file's
// bytes before and after.
import { execFileSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';

/** The glue without its comment lines and indentation, or `null` where that is not safe. */
export function stripped(source) {
  const lines = source.split('\n');
  if (lines.some((l) => (l.split('`').length - 1) % 2 === 1 || l.endsWith('\\'))) return null;
  const kept = [];
  let inComment = false;
  for (const line of lines) {
    const text = line.trim();
    if (inComment) {
      // A block comment's lines each start with `*` in the glue, and it ends at a line's end;
      // anything else is not what this expects.
      const close = text.indexOf('*/');
      if (!text.startsWith('*') || (close !== -1 && close !== text.length - 2)) return null;
      inComment = close === -1;
      continue;
    }
    if (text.startsWith('//')) continue;
    if (text.startsWith('/*')) {
      const close = text.indexOf('*/', 2);
      if (close === -1) {
        inComment = true;
        continue;
      }
      // A comment and code on one line stay as they are.
      if (close === text.length - 2) continue;
    }
    if (text !== '') kept.push(text);
  }
  return inComment ? null : `${kept.join('\n')}\n`;
}

/** Whether Node parses `source` as an ES module. */
function parses(source) {
  const dir = mkdtempSync(path.join(tmpdir(), 'icepole-glue-'));
  try {
    const file = path.join(dir, 'glue.mjs');
    writeFileSync(file, source);
    execFileSync(process.execPath, ['--check', file], { stdio: 'ignore' });
    return true;
  } catch {
    return false;
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/** The subresource-integrity hash Trunk writes, without its `sha384-`. */
const sri = (text) => createHash('sha384').update(text).digest('base64');

const args = process.argv.slice(2);
const page = args[0] === '--page' ? args[1] : null;
for (const file of page ? args.slice(2) : args) {
  const source = readFileSync(file, 'utf8');
  const result = stripped(source);
  if (result === null || !parses(result)) {
    console.warn(`strip-js-glue: ${file} left as it is (a literal spans lines, or the result does not parse)`);
    continue;
  }
  if (result.length >= source.length) continue; // nothing to strip (a one-line snippet)
  writeFileSync(file, result);
  if (page && result !== source) {
    const html = readFileSync(page, 'utf8');
    writeFileSync(page, html.replaceAll(`sha384-${sri(source)}`, `sha384-${sri(result)}`));
  }
  console.log(`strip-js-glue: ${file}: ${source.length} -> ${result.length} bytes`);
}
