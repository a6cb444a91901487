// Browser benchmarks of the DQN lesson's training in Web Workers, against issue 17's targets:
// ten seeds of each recipe (wall time and frame rate, every seed checked against the command
// line), the improved recipe solving each of seeds 500-509 in a worker, and the same recipe on
// the page's main thread (workers=0). Each figure is printed as a `[perf]` line beside the
// command line's own time for the same runs, measured just before it: the machine's speed
// drifts, and the ratio is what carries from one machine to another.
//
// Run by scripts/bench-browser.sh. ICEPOLE_DQN_SEEDS narrows the solving seeds (`500,503` or
// `500-502`); ICEPOLE_BENCH_SEED sets the first of the ten seeds (0 by default, the lesson's).
import assert from 'node:assert/strict';
import { withApp, appBaseUrl, browser, speedTarget, timingTest, liveWorkers } from '../harness.mjs';
import { cliRuns, pageRuns, openDqn, trainSeeds, trainUntilSolved } from '../dqn-runs.mjs';

await appBaseUrl();
await browser();

/** `cliRuns`, and the wall time it took in seconds. */
function timedCliRuns(recipe, seed, runs) {
  const t0 = performance.now();
  const runsByKey = cliRuns(recipe, seed, runs);
  return { runs: runsByKey, seconds: (performance.now() - t0) / 1000 };
}

/** The seeds the solving benchmark runs: ICEPOLE_DQN_SEEDS (`500-509`, or `500,503`), else 500-509. */
function solvingSeeds() {
  const given = process.env.ICEPOLE_DQN_SEEDS ?? '500-509';
  const range = given.match(/^(\d+)-(\d+)$/);
  if (!range) return given.split(',').map(Number);
  const [low, high] = [Number(range[1]), Number(range[2])];
  return Array.from({ length: high - low + 1 }, (_, i) => low + i);
}

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

timingTest('ten seeds of each recipe in workers: the command line\'s results, within 40 s at 55 fps', async (t) => {
  const seed = Number(process.env.ICEPOLE_BENCH_SEED ?? 0);
  const lesson = timedCliRuns('lesson', seed, 10);
  const improved = timedCliRuns('improved', seed, 10);
  const expected = new Map([...lesson.runs, ...improved.runs]);
  console.log(`[perf] the command line's same twenty runs (seeds ${seed}-${seed + 9}): ${(lesson.seconds + improved.seconds).toFixed(1)} s wall (lesson ${lesson.seconds.toFixed(1)} s, improved ${improved.seconds.toFixed(1)} s)`);
  await withApp(t, `?lesson=dqn&seed=${seed}`, async ({ page }) => {
    await openDqn(page);
    const run = await trainSeeds(page, 300_000);
    assert.ok(run.finished, 'every seed finished');
    console.log(`[perf] ten seeds: worst frame gap ${run.worstGapMs.toFixed(0)} ms`);
    speedTarget(t, '10 seeds of each DQN recipe in workers, wall time', run.wallMs / 1000, { target: 40, sanity: 300, unit: 's' });
    speedTarget(t, '10 seeds of each DQN recipe in workers, frame rate', run.fps, { target: 55, sanity: 20, unit: 'fps', higherIsBetter: true });
    assert.deepEqual(await pageRuns(page), expected, 'each seed as the command line trains it');
    assert.equal(await liveWorkers(page), 0, 'every worker was terminated once its seeds were done');
  });
});

timingTest('the improved recipe solves each of seeds 500-509 (or ICEPOLE_DQN_SEEDS) within 10 s in a worker', async (t) => {
  const walls = [];
  for (const seed of solvingSeeds()) {
    const cli = timedCliRuns('improved', seed, 1);
    const after = cli.runs.get(`improved:${seed}`).split(':')[0];
    await withApp(t, `?lesson=dqn&seed=${seed}&recipe=improved&draw_every=10`, async ({ page }) => {
      await openDqn(page);
      const run = await trainUntilSolved(page, 180_000);
      assert.ok(run.finished, 'solved');
      const seconds = run.wallMs / 1000;
      walls.push(seconds);
      console.log(`[perf] seed ${seed}: the command line's run took ${cli.seconds.toFixed(1)} s wall, ${(seconds / cli.seconds).toFixed(2)}x`);
      speedTarget(t, `DQN improved recipe, seed ${seed}, wall time to solve in a worker`, seconds, { target: 10, sanity: 120, unit: 's' });
      assert.match(await page.locator('.dqn-log').innerText(), new RegExp(`Solved after ${after} trials`));
    });
  }
  const within = walls.filter((s) => s <= 10).length;
  console.log(`[perf] seeds ${solvingSeeds().join(', ')}: ${Math.min(...walls).toFixed(1)}-${Math.max(...walls).toFixed(1)} s, median ${median(walls).toFixed(1)} s, ${within} of ${walls.length} within 10 s`);
});

timingTest('without workers (workers=0) the improved recipe solves seed 5 on the main thread within 20 s', async (t) => {
  const cli = timedCliRuns('improved', 5, 1);
  const after = cli.runs.get('improved:5').split(':')[0];
  await withApp(t, '?lesson=dqn&seed=5&recipe=improved&draw_every=10&workers=0', async ({ page }) => {
    await openDqn(page);
    const run = await trainUntilSolved(page, 180_000);
    assert.ok(run.finished, 'solved');
    const seconds = run.wallMs / 1000;
    console.log(`[perf] seed 5 on the main thread: the command line's run took ${cli.seconds.toFixed(1)} s wall, ${(seconds / cli.seconds).toFixed(2)}x`);
    speedTarget(t, 'DQN improved recipe on the main thread (workers=0), wall time to solve', seconds, { target: 20, sanity: 120, unit: 's' });
    assert.match(await page.locator('.dqn-log').innerText(), new RegExp(`Solved after ${after} trials`));
    assert.equal(await liveWorkers(page), 0, 'no worker started');
  });
});
