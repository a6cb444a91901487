// The DQN lesson's runs as the end-to-end tests and the browser benchmarks both read them: the
// command line's runs, the page's finished seeds in the same form, and the page's training
// driven from inside the page, so that its clock and frames are the page's own.
import { execFileSync } from 'node:child_process';
import { waitForApp, icepoleCli } from './harness.mjs';

/** The command line's runs: `recipe:seed` -> `solved_after:episodes_run:env_steps`, as the page writes them. */
export function cliRuns(recipe, seed, runs) {
  const out = execFileSync(icepoleCli(), ['cartpole', 'dqn', '--recipe', recipe, '--seed', String(seed), '--runs', String(runs), '--json'], { encoding: 'utf8' });
  return new Map(out.trim().split('\n').map((line) => {
    const r = JSON.parse(line);
    return [`${recipe}:${r.seed}`, `${r.solved_after ?? 'none'}:${r.episodes_run}:${r.env_steps}`];
  }));
}

/** The page's finished seeds, in the same form. */
export async function pageRuns(page) {
  const text = await page.locator('.dqn-seeds').getAttribute('data-results');
  return new Map(text.trim().split(/\s+/).filter(Boolean).map((entry) => {
    const [recipe, seed, ...rest] = entry.split(':');
    return [`${recipe}:${seed}`, rest.join(':')];
  }));
}

/** Waits for the DQN lesson and its survival chart. */
export async function openDqn(page) {
  await waitForApp(page);
  await page.waitForSelector('.dqn-lesson canvas.survival', { timeout: 5_000 });
}

/** Sets how many seeds of each recipe the seeds panel trains. */
export async function setSeedCount(page, count) {
  await page.locator('#seeds-count').fill(String(count));
  await page.locator('#seeds-count').blur();
}

/**
 * Clicks the seeds' Train button and records frames until every seed is over (or `limitMs`).
 * Resolves to `{ done, wallMs, fps, worstGapMs }`.
 */
export async function trainSeeds(page, limitMs) {
  return page.evaluate((limitMs) => new Promise((resolve) => {
    const section = document.querySelector('.dqn-seeds');
    const start = [...section.querySelectorAll('button')].find((b) => b.textContent.startsWith('Train'));
    const stamps = [];
    const t0 = performance.now();
    start.click();
    const tick = (t) => {
      stamps.push(t);
      const done = section.dataset.phase === 'done';
      if (done || t - t0 > limitMs) {
        const gaps = stamps.slice(1).map((s, i) => s - stamps[i]);
        resolve({
          done,
          wallMs: t - t0,
          fps: (stamps.length - 1) / ((stamps.at(-1) - stamps[0]) / 1000),
          worstGapMs: Math.max(...gaps),
        });
      } else requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  }), limitMs);
}

/** Clicks the lesson's own Train button and resolves to the milliseconds until its log says solved. */
export async function trainUntilSolved(page) {
  return page.evaluate(() => new Promise((resolve) => {
    const log = document.querySelector('.dqn-log');
    const t0 = performance.now();
    [...document.querySelectorAll('.dqn-lesson .controls button')][0].click();
    const tick = () => (/Solved after \d+ trials/.test(log.textContent) ? resolve(performance.now() - t0) : requestAnimationFrame(tick));
    tick();
  }));
}
