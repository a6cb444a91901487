// Training in Web Workers: the worker's code loads on first use; ten seeds of each DQN recipe
// give, seed for seed, what `icepole cartpole dqn --recipe R --seed S --runs N --json` prints
// (the command line runs in this test, before the page does); pause, resume and cancel leave
// nothing running; a seed whose settings the core rejects is reported and the others go on;
// without workers (workers=0) the page trains on its main thread, says so, and gives the same
// run; and the improved recipe solves seeds 500, 503 and 509 within 10 s each in a worker
// (ICEPOLE_DQN_SEEDS=500-509 runs all ten).
// The live workers are counted by the page's root element's data-training-workers attribute.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { withApp, waitForApp, appBaseUrl, browser, speedTarget, seriousAxeViolations, icepoleCli } from '../harness.mjs';

await appBaseUrl();
await browser();

/** The command line's runs: `recipe:seed` -> `solved_after:episodes_run:env_steps`, as the page writes them. */
function cliRuns(recipe, seed, runs) {
  const out = execFileSync(icepoleCli(), ['cartpole', 'dqn', '--recipe', recipe, '--seed', String(seed), '--runs', String(runs), '--json'], { encoding: 'utf8' });
  return new Map(out.trim().split('\n').map((line) => {
    const r = JSON.parse(line);
    return [`${recipe}:${r.seed}`, `${r.solved_after ?? 'none'}:${r.episodes_run}:${r.env_steps}`];
  }));
}

/** The page's finished seeds, in the same form. */
async function pageRuns(page) {
  const text = await page.locator('.dqn-seeds').getAttribute('data-results');
  return new Map(text.trim().split(/\s+/).filter(Boolean).map((entry) => {
    const [recipe, seed, ...rest] = entry.split(':');
    return [`${recipe}:${seed}`, rest.join(':')];
  }));
}

/** A request for the worker's script, which carries the page's build (`?build=`). */
const isWorkerScript = (url) => new URL(url).pathname.endsWith('/worker-start.js');
const liveWorkers = (page) => page.evaluate(() => Number(document.documentElement.dataset.trainingWorkers ?? 0));
const phase = (page) => page.locator('.dqn-seeds').getAttribute('data-phase');

async function openDqn(page) {
  await waitForApp(page);
  await page.waitForSelector('.dqn-lesson canvas.survival', { timeout: 5_000 });
}

/** Clicks the seeds' Train button and records frames until every seed is over (or `limitMs`). */
async function trainSeeds(page, limitMs) {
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

test('the worker\'s code loads on first use, not with the page', async (t) => {
  await withApp(t, '?lesson=dqn&seed=5&recipe=improved', async ({ page }) => {
    const requested = [];
    page.on('request', (r) => requested.push(r.url()));
    await openDqn(page);
    await page.waitForTimeout(500);
    assert.deepEqual(requested.filter((u) => /worker/.test(u)), [], 'nothing of the worker before Train');
    assert.match(await page.locator('#dqn-backend').innerText(), /Web Workers/);
    const before = requested.length;
    await page.getByRole('button', { name: 'Train', exact: true }).click();
    await page.waitForFunction(() => /Episode [1-9]/.test(document.querySelector('.dqn-status').textContent));
    const after = requested.slice(before);
    assert.ok(after.some(isWorkerScript), 'the worker started');
    // The page imported the second bundle already; the worker imports it once more.
    assert.ok(after.some((u) => u.endsWith('/icepole-more.js')), 'the worker loaded the second bundle');
    assert.equal(await liveWorkers(page), 1);
    // Reset terminates it: nothing is left running.
    await page.getByRole('button', { name: 'Reset' }).click();
    assert.equal(await liveWorkers(page), 0);
  });
});

test('ten seeds of each recipe give the command line\'s results, within 40 s', async (t) => {
  const seed = 0;
  const expected = new Map([...cliRuns('lesson', seed, 10), ...cliRuns('improved', seed, 10)]);
  assert.equal(expected.size, 20);
  await withApp(t, `?lesson=dqn&seed=${seed}`, async ({ page, screenshot }) => {
    await openDqn(page);
    const run = await trainSeeds(page, 180_000);
    t.diagnostic(`done=${run.done} wall=${(run.wallMs / 1000).toFixed(1)} s fps=${run.fps.toFixed(1)} worst gap=${run.worstGapMs.toFixed(0)} ms`);
    assert.ok(run.done, 'every seed finished');
    speedTarget(t, '10 seeds of each DQN recipe in workers, wall time', run.wallMs / 1000, { target: 40, sanity: 180, unit: 's' });
    speedTarget(t, 'DQN seeds training, frame rate', run.fps, { target: 55, sanity: 20, unit: 'fps', higherIsBetter: true });
    const got = await pageRuns(page);
    assert.deepEqual(got, expected, 'each seed as the command line trains it');
    // The tally in words, from the same numbers.
    const solved = (recipe) => [...expected].filter(([k, v]) => k.startsWith(`${recipe}:`) && !v.startsWith('none')).length;
    const status = await page.locator('#seeds-status').innerText();
    assert.match(status, new RegExp(`The lesson's recipe solved ${solved('lesson')} of 10 seeds`));
    assert.match(status, new RegExp(`the improved recipe solved ${solved('improved')} of 10 seeds`));
    assert.match(await page.locator('#seeds-improved').getAttribute('aria-label'), /Seed 0: solved after \d+\./);
    assert.equal(await liveWorkers(page), 0, 'every worker was terminated once its seeds were done');
    await page.locator('.dqn-seeds').scrollIntoViewIfNeeded();
    await screenshot('seeds');
    assert.deepEqual(await seriousAxeViolations(page), []);
  });
});

test('pause, resume and cancel, and leaving the lesson, leave nothing running', async (t) => {
  await withApp(t, '?lesson=dqn&seed=20', async ({ page }) => {
    await openDqn(page);
    await page.locator('#seeds-count').fill('3');
    await page.locator('#seeds-count').blur();
    await page.getByRole('button', { name: 'Train 3 seeds of each recipe', exact: true }).click();
    await page.waitForFunction(() => /episode [1-9]/.test(document.querySelector('#seeds-improved').getAttribute('aria-label')), null, { timeout: 30_000 });
    assert.ok(await liveWorkers(page) >= 1);
    const label = () => page.locator('#seeds-improved').getAttribute('aria-label');
    await page.getByRole('button', { name: 'Pause' }).click();
    assert.equal(await phase(page), 'paused');
    await page.waitForTimeout(400); // the answers to the pause arrive
    const paused = await label();
    await page.waitForTimeout(1500);
    assert.equal(await label(), paused, 'nothing trains while paused');
    await page.getByRole('button', { name: 'Resume' }).click();
    await page.waitForFunction((before) => document.querySelector('#seeds-improved').getAttribute('aria-label') !== before, paused, { timeout: 30_000 });
    await page.getByRole('button', { name: 'Cancel' }).click();
    assert.equal(await phase(page), 'cancelled');
    assert.equal(await liveWorkers(page), 0, 'cancel terminates every worker');
    const cancelled = await label();
    await page.waitForTimeout(1500);
    assert.equal(await label(), cancelled, 'no progress after cancel');
    // The lesson's own run: leaving the lesson terminates its worker.
    await page.getByRole('button', { name: 'Train', exact: true }).click();
    await page.waitForFunction(() => Number(document.documentElement.dataset.trainingWorkers) === 1);
    await page.getByRole('navigation', { name: 'Lessons' }).getByRole('link', { name: /CartPole/ }).click();
    await page.waitForFunction(() => Number(document.documentElement.dataset.trainingWorkers) === 0);
  });
});

test('a seed whose settings the core rejects is reported, and the others go on', async (t) => {
  // A replay memory of 10 is too small for the improved recipe's 1,000-step warm-up, not for
  // the lesson's recipe.
  await withApp(t, '?lesson=dqn&seed=0&memory=10', async ({ page }) => {
    await openDqn(page);
    await page.locator('#seeds-count').fill('2');
    await page.locator('#seeds-count').blur();
    await trainSeeds(page, 120_000);
    const status = await page.locator('#seeds-status').innerText();
    assert.match(status, /the improved recipe solved 0 of 2 seeds, 2 stopped by an error/);
    assert.match(await page.locator('#seeds-improved').getAttribute('aria-label'), /Seed 0: failed: Cannot train with these settings: .*learning_starts/);
    const got = await pageRuns(page);
    assert.equal(got.get('improved:0'), 'failed:0:0');
    // The lesson's recipe with a memory of 10 is not the command line's default run: only
    // check that its seeds went on to an end of their own.
    for (const s of [0, 1]) assert.match(got.get(`lesson:${s}`), /^(\d+|none):\d+:\d+$/);
  });
});

test('without workers (workers=0) the page trains on its main thread, says so, and the run is the same', async (t) => {
  await withApp(t, '?lesson=dqn&seed=5&recipe=improved&draw_every=10&workers=0', async ({ page }) => {
    const requested = [];
    page.on('request', (r) => requested.push(r.url()));
    await openDqn(page);
    assert.match(await page.locator('#dqn-backend').innerText(), /on the page's main thread.*workers=0/);
    const t0 = Date.now();
    await page.getByRole('button', { name: 'Train', exact: true }).click();
    await page.waitForFunction(() => /Solved after \d+ trials/.test(document.querySelector('.dqn-log').textContent), null, { timeout: 120_000 });
    speedTarget(t, 'DQN improved recipe on the main thread (workers=0), wall time to solve', (Date.now() - t0) / 1000, { target: 20, sanity: 120, unit: 's' });
    assert.match(await page.locator('.dqn-log').innerText(), /Solved after 74 trials/);
    assert.equal(await liveWorkers(page), 0, 'no worker started');
    assert.ok(!requested.some(isWorkerScript), 'no worker script requested');
  });
});

/** The seeds the solving test runs: ICEPOLE_DQN_SEEDS (`500-509`, or `500,503`), else 500, 503, 509. */
function solvingSeeds() {
  const given = process.env.ICEPOLE_DQN_SEEDS;
  if (!given) return [500, 503, 509];
  const range = given.match(/^(\d+)-(\d+)$/);
  if (!range) return given.split(',').map(Number);
  const [low, high] = [Number(range[1]), Number(range[2])];
  return Array.from({ length: high - low + 1 }, (_, i) => low + i);
}

test('the improved recipe solves seeds 500, 503 and 509 (or ICEPOLE_DQN_SEEDS) within 10 s each in a worker', async (t) => {
  for (const seed of solvingSeeds()) {
    const expected = cliRuns('improved', seed, 1);
    await withApp(t, `?lesson=dqn&seed=${seed}&recipe=improved&draw_every=10`, async ({ page }) => {
      await openDqn(page);
      const wallMs = await page.evaluate(() => new Promise((resolve) => {
        const log = document.querySelector('.dqn-log');
        const t0 = performance.now();
        [...document.querySelectorAll('.dqn-lesson .controls button')][0].click();
        const tick = () => (/Solved after \d+ trials/.test(log.textContent) ? resolve(performance.now() - t0) : requestAnimationFrame(tick));
        tick();
      }));
      speedTarget(t, `DQN improved recipe, seed ${seed}, wall time to solve in a worker`, wallMs / 1000, { target: 10, sanity: 90, unit: 's' });
      const after = expected.get(`improved:${seed}`).split(':')[0];
      assert.match(await page.locator('.dqn-log').innerText(), new RegExp(`Solved after ${after} trials`));
    });
  }
});
