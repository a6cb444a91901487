// The end-to-end harness: serves the release build (dist/) on 127.0.0.1 under a sub-path, as a
// course site would, drives Debian's Chromium headless through playwright-core, fails a test on
// any console error or uncaught exception, and saves a screenshot of the page a test failed on
// (of every page it visits with ICEPOLE_SCREENSHOTS=all).
import { after, test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdir } from 'node:fs/promises';
import { existsSync, statSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { chromiumArgs, serveDist } from './static-server.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
export const repoRoot = path.resolve(here, '..');
/**
 * The `icepole` command line the tests compare the page with: ICEPOLE_CLI if set, else the
 * newest of target/release and target/debug (`cargo test` builds the debug one), else a debug
 * build made now.
 */
export function icepoleCli() {
  if (process.env.ICEPOLE_CLI) return path.resolve(repoRoot, process.env.ICEPOLE_CLI);
  const built = ['release', 'debug']
    .map((profile) => path.join(repoRoot, 'target', profile, 'icepole'))
    .filter((bin) => existsSync(bin))
    .sort((a, b) => statSync(b).mtimeMs - statSync(a).mtimeMs);
  if (built.length > 0) return built[0];
  execFileSync('cargo', ['build', '-p', 'icepole-cli'], { cwd: repoRoot, stdio: 'inherit' });
  return path.join(repoRoot, 'target', 'debug', 'icepole');
}
export const distDir = process.env.ICEPOLE_DIST ?? path.join(repoRoot, 'dist');
export const screenshotDir = path.join(here, 'screenshots');
/** The app is served below this sub-path, to prove its asset URLs are relative. */
export const subPath = '/course/week-5/icepole/';

let serverPromise;
let browserPromise;
let server;
let launched;

// Registered at import, on the file's root: a hook registered inside a test would run when
// that test ends and close the browser under the next one.
after(async () => {
  await launched?.close();
  server?.close();
});

/** Serves `distDir` below `subPath` on a free loopback port; resolves to the app's base URL. */
export function appBaseUrl() {
  serverPromise ??= (async () => {
    assert.ok(existsSync(path.join(distDir, 'index.html')),
      `no release build at ${distDir}: run \`trunk build --release\` first`);
    const served = await serveDist(distDir, subPath);
    server = served.server;
    return served.base;
  })();
  return serverPromise;
}

/**
 * One headless Chromium per test file, closed when the file is done. Playwright's `launch`
 * gives it a fresh temporary profile of its own, and each test gets a new context on top.
 */
export function browser() {
  browserPromise ??= (async () => {
    launched = await chromium.launch({
      executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
      args: chromiumArgs,
    });
    return launched;
  })();
  return browserPromise;
}

function screenshotName(t, suffix) {
  const base = t.fullName ?? t.name;
  return `${base}${suffix}`.replace(/[^a-z0-9]+/gi, '-').replace(/^-|-$/g, '').toLowerCase();
}

/**
 * Opens the app at `query` (for example `?lesson=frozenlake&seed=3`) in a new page, runs `body`
 * with it, then fails the test on any console error or page error (keeping a screenshot of it).
 *
 * `body` receives `{ page, url, errors, screenshot(label) }`; set `options.viewport` and
 * `options.deviceScaleFactor` to test a phone or a projector, `options.allowConsoleErrors` to a
 * regex for errors a test provokes on purpose (none should be needed: the app reports bad input
 * in the page, not the console).
 */
export async function withApp(t, query, body, options = {}) {
  const base = await appBaseUrl();
  const context = await (await browser()).newContext({
    viewport: options.viewport ?? { width: 1280, height: 900 },
    deviceScaleFactor: options.deviceScaleFactor ?? 1,
    reducedMotion: options.reducedMotion ?? 'no-preference',
    colorScheme: options.colorScheme ?? 'light',
    acceptDownloads: true,
    // The offline cache is tested on its own (offline.test.mjs); elsewhere a worker installing
    // every file of the build would only slow each test down.
    serviceWorkers: options.serviceWorkers ?? 'block',
  });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (message) => {
    if (message.type() === 'error' && !(options.allowConsoleErrors?.test(message.text()))) {
      errors.push(`console error: ${message.text()}`);
    }
  });
  page.on('pageerror', (error) => errors.push(`uncaught exception: ${error.message}`));
  // A request the page's own navigation cut short (a test moving on while a lesson's text still
  // loads) is aborted, not failed; every other failure counts.
  page.on('requestfailed', (request) => {
    if (request.failure()?.errorText !== 'net::ERR_ABORTED') errors.push(`request failed: ${request.url()} (${request.failure()?.errorText})`);
  });
  page.on('response', (response) => {
    if (response.status() >= 400) errors.push(`HTTP ${response.status()}: ${response.url()}`);
  });
  await mkdir(screenshotDir, { recursive: true });
  let shots = 0;
  const capture = async (label = '') => {
    shots += 1;
    const name = screenshotName(t, label ? `-${label}` : shots > 1 ? `-${shots}` : '');
    await page.screenshot({ path: path.join(screenshotDir, `${name}.png`), fullPage: true });
  };
  // A full-page screenshot takes about a second here, and a passing test's is only looked at in
  // review: by default only the page a test failed on is kept, and ICEPOLE_SCREENSHOTS=all keeps
  // every page and every state a test names.
  const everyShot = process.env.ICEPOLE_SCREENSHOTS === 'all';
  const screenshot = (label) => (everyShot ? capture(label) : Promise.resolve());
  const url = `${base}${query ?? ''}`;
  let passed = false;
  try {
    await page.goto(url, { waitUntil: 'load' });
    await body({ page, url, base, errors, screenshot });
    passed = errors.length === 0;
  } finally {
    if (!passed || everyShot) await capture('final').catch(() => {});
    await context.close();
  }
  assert.deepEqual(errors, [], 'the page logged errors');
}

/**
 * Waits until the Yew app has mounted (its shell is in the DOM) and, for a lesson of the second
 * bundle, until that bundle has loaded and drawn its lesson.
 */
export async function waitForApp(page) {
  await page.waitForSelector('[data-app-ready]', { timeout: 10_000 });
  await page.waitForFunction(() => {
    const bundled = document.querySelector('.lesson-bundle');
    return !bundled || bundled.childElementCount > 0;
  }, null, { timeout: 10_000 });
}

/** A cheap fingerprint of the pixels of the canvas with the id `id`. */
export const canvasHash = (page, id) => page.evaluate((id) => {
  const c = document.getElementById(id);
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let h = 0;
  for (let i = 0; i < d.length; i += 7) h = (h * 31 + d[i]) >>> 0;
  return h;
}, id);

/** How many training workers the page has alive (its root element's data-training-workers). */
export const liveWorkers = (page) => page.evaluate(() => Number(document.documentElement.dataset.trainingWorkers ?? 0));

/** Runs axe-core in the page and returns the serious and critical violations. */
export async function seriousAxeViolations(page) {
  await page.addScriptTag({ path: path.join(here, 'node_modules/axe-core/axe.min.js') });
  const result = await page.evaluate(async () => window.axe.run(document));
  return result.violations
    .filter((v) => v.impact === 'serious' || v.impact === 'critical')
    .map((v) => `${v.id} (${v.impact}): ${v.help} at ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`);
}

/** The names of the tests that time the page ({@link timingTest}). */
const TIMING = /^timing: /;

/**
 * A test that times the page (a `[perf]` line, or a check of the gaps between frames), named
 * `timing: <name>`. The test command runs these one at a time, on a machine with nothing else
 * to do (`--test-name-pattern='^timing: '`), and the others two files at a time, with
 * ICEPOLE_E2E=untimed, which skips these (scripts/test.sh).
 */
export function timingTest(name, body) {
  const skip = process.env.ICEPOLE_E2E === 'untimed' && 'timed on its own (scripts/test.sh)';
  return test(`timing: ${name}`, { skip }, body);
}

/**
 * Reports a speed figure against its target and fails only past a sanity bound.
 *
 * Wall-clock targets (1 s to render, 55 fps, 10 s to solve) are measurements, not pass/fail
 * facts on a shared 2-core machine: the figure is printed as a `[perf]` line for the README,
 * the test fails when it is past `sanity` (a frozen page, a stalled loop), and
 * ICEPOLE_STRICT_TARGETS=1 makes the target itself binding, for a run on a quiet machine.
 *
 * Only a {@link timingTest} may call it.
 */
export function speedTarget(t, label, measured, { target, sanity, unit, higherIsBetter = false }) {
  assert.ok(TIMING.test(t.name), `"${t.name}" times the page: make it a timingTest`);
  const meets = (bound) => (higherIsBetter ? measured >= bound : measured <= bound);
  const line = `[perf] ${label}: ${measured.toFixed(1)} ${unit} (target ${higherIsBetter ? '>=' : '<='} ${target} ${unit}${meets(target) ? ', met' : ', NOT met'})`;
  t.diagnostic(line);
  console.log(line);
  assert.ok(meets(sanity), `${label}: ${measured.toFixed(1)} ${unit} is past the sanity bound ${sanity} ${unit}`);
  if (process.env.ICEPOLE_STRICT_TARGETS === '1') {
    assert.ok(meets(target), `${label}: ${measured.toFixed(1)} ${unit}, target ${target} ${unit}`);
  }
}

/**
 * The text of every notice on the page: the shell's (the URL's values) and, for a lesson of the
 * second bundle, the lesson's own.
 */
export async function noticesText(page) {
  return (await page.locator('.notices').allInnerTexts()).join('\n');
}
