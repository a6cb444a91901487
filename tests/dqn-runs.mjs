// The DQN lesson's runs as the end-to-end tests and the browser benchmarks both read them: the
// command line's runs, the page's finished seeds in the same form, and the page's training,
// driven from inside the page so that its clock and frames are the page's own.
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
 * Clicks a Train button and records the page's frames until its run is over, or `limitMs`
 * passes: the seeds panel's (`seeds`: every seed done) or the lesson's own (`lesson`: the log
 * says solved). The clock and the frames are the page's own. Resolves to
 * `{ finished, wallMs, fps, worstGapMs }`.
 */
function trainRecordingFrames(page, which, limitMs) {
  return page.evaluate(([which, limitMs]) => new Promise((resolve) => {
    const seeds = document.querySelector('.dqn-seeds');
    const log = document.querySelector('.dqn-log');
    const start = which === 'seeds'
      ? [...seeds.querySelectorAll('button')].find((b) => b.textContent.startsWith('Train'))
      : document.querySelector('.dqn-lesson .controls button');
    const finished = which === 'seeds'
      ? () => seeds.dataset.phase === 'done'
      : () => /Solved after \d+ trials/.test(log.textContent);
    const stamps = [];
    const t0 = performance.now();
    start.click();
    const tick = (t) => {
      stamps.push(t);
      const over = finished();
      if (over || t - t0 > limitMs) {
        const gaps = stamps.slice(1).map((s, i) => s - stamps[i]);
        resolve({
          finished: over,
          wallMs: t - t0,
          fps: (stamps.length - 1) / ((stamps.at(-1) - stamps[0]) / 1000),
          worstGapMs: Math.max(...gaps),
        });
      } else requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  }), [which, limitMs]);
}

/** Trains the seeds panel's seeds of both recipes ({@link trainRecordingFrames}). */
export const trainSeeds = (page, limitMs) => trainRecordingFrames(page, 'seeds', limitMs);

/** Trains the lesson's own run until its log says solved ({@link trainRecordingFrames}). */
export const trainUntilSolved = (page, limitMs) => trainRecordingFrames(page, 'lesson', limitMs);
