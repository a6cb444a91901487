// The CliffWalking lesson: three agents raced on the same seeds within a second without
// freezing the page, the book's figure growing, each agent's greedy paths on its grid, the
// guesses answered by the run (checked against the command line's greedy paths for the same
// seeds), the epsilon control, slippery ground, the URL's settings and their notices. The race
// trains in Web Workers: it gives the command line's numbers, and with workers=0 (the main
// thread, a slice per frame) the same pixels; no worker is left after the race, Reset or
// leaving the lesson (the page's root element counts them in data-training-workers).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { withApp, waitForApp, seriousAxeViolations, appBaseUrl, browser, speedTarget, repoRoot, icepoleCli, timingTest, canvasHash, liveWorkers } from '../harness.mjs';

// Start the server and the browser at the top level, so their `after` hooks close them when
// the whole file is done rather than after the first test.
await appBaseUrl();
await browser();

const LESSON = '?lesson=cliffwalking&seed=0';

/**
 * Presses Train and resolves to `{ ms, firstMs, longestFrame, midHash, mostWorkers }`: the wall
 * time until every run has finished, the time until the first episodes are in (with workers,
 * their start-up), the longest gap between two animation frames meanwhile, the chart's
 * fingerprint part-way through, and the most workers alive at once.
 */
async function train(page) {
  // The lesson comes in the second bundle, after the shell is ready: wait for its button.
  await page.getByRole('button', { name: 'Train', exact: true }).waitFor();
  return page.evaluate(async () => {
    const bar = document.getElementById('cliff-progress');
    const button = [...document.querySelectorAll('button')].find((b) => b.textContent === 'Train');
    const chart = document.getElementById('cliff-chart');
    const hash = () => {
      const d = chart.getContext('2d').getImageData(0, 0, chart.width, chart.height).data;
      let h = 0;
      for (let i = 0; i < d.length; i += 7) h = (h * 31 + d[i]) >>> 0;
      return h;
    };
    let last = performance.now();
    let longestFrame = 0;
    let midHash = null;
    let mostWorkers = 0;
    let firstMs = null;
    const t0 = performance.now();
    button.click();
    await new Promise((resolve) => {
      const tick = (t) => {
        longestFrame = Math.max(longestFrame, t - last);
        last = t;
        if (midHash === null && Number(bar.value) > 0.3) midHash = hash();
        mostWorkers = Math.max(mostWorkers, Number(document.documentElement.dataset.trainingWorkers ?? 0));
        if (firstMs === null && Number(bar.value) > 0) firstMs = Math.max(0, t - t0);
        if (bar.dataset.finished === 'true') resolve();
        else requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
    });
    return { ms: performance.now() - t0, firstMs, longestFrame, midHash, mostWorkers };
  });
}

/** Waits until no training worker is alive (a worker ends when its last run has reported). */
const noWorkerLeft = (page) => page.waitForFunction(() => Number(document.documentElement.dataset.trainingWorkers ?? 0) === 0, null, { timeout: 5_000 });

/**
 * What a finished race shows: the status line, the chart's and each grid's pixels (once two
 * looks 100 ms apart agree: the canvases draw after the page's last update), the captions.
 */
async function raceResult(page) {
  const ids = ['cliff-chart', 'cliff-grid-q', 'cliff-grid-sarsa', 'cliff-grid-expected'];
  const look = () => page.evaluate((ids) => ids.map((id) => {
    const c = document.getElementById(id);
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let h = 0;
    for (let i = 0; i < d.length; i += 7) h = (h * 31 + d[i]) >>> 0;
    return h;
  }), ids);
  let hashes = await look();
  for (let i = 0; i < 20; i += 1) {
    await page.waitForTimeout(100);
    const again = await look();
    if (again.join() === hashes.join()) break;
    hashes = again;
  }
  return {
    status: await page.locator('#cliff-status').innerText(),
    hashes,
    captions: await page.locator('.cliff-grid > figcaption').allInnerTexts(),
  };
}

/** The RGB of the pixel at the centre of `state`'s cell on a 4 x 12 grid canvas. */
const cellPixel = (page, id, state) => page.evaluate(([id, state]) => {
  const c = document.getElementById(id);
  const size = Math.min(c.width / 12, c.height / 4);
  const x = Math.floor((state % 12 + 0.5) * size);
  const y = Math.floor((Math.floor(state / 12) + 0.5) * size);
  return [...c.getContext('2d').getImageData(x, y, 1, 1).data.slice(0, 3)];
}, [id, state]);

/** Whether a pixel is a path's blue rather than the ground's pale green. */
const isPath = ([r, g, b]) => b > r + 40;

/** The way a path goes, as the lesson classifies it: the highest row it climbs to. */
function kindOf(states, reachesGoal) {
  if (!reachesGoal) return 'no-goal';
  const top = Math.min(...states.map((s) => Math.floor(s / 12)));
  return top === 0 ? 'top' : top === 1 ? 'middle' : 'edge';
}

/** The command line's runs, one JSON object each, for `runs` seeds from `seed` (built by `cargo test`). */
function cliRuns(algo, { seed, runs, epsilon = 0.1, slippery = false, episodes = 500 }) {
  const cli = icepoleCli();
  const args = ['cliffwalking', 'td', '--algo', algo, '--seed', String(seed), '--runs', String(runs),
    '--epsilon', String(epsilon), '--episodes', String(episodes), '--json', ...(slippery ? ['--slippery'] : [])];
  return execFileSync(cli, args, { encoding: 'utf8' }).trim().split('\n').map((line) => JSON.parse(line));
}

/** The command line's greedy paths for `runs` seeds from `seed`, as kinds. */
const cliPaths = (algo, options) => cliRuns(algo, options)
  .map((run) => kindOf(run.greedy_path, run.greedy_return !== null));

/** The most common kind and its count (the first of edge, middle, top, no-goal on ties). */
function majority(kinds) {
  const order = ['edge', 'middle', 'top', 'no-goal'];
  const counts = order.map((k) => kinds.filter((x) => x === k).length);
  const best = counts.indexOf(Math.max(...counts));
  return { kind: order[best], count: counts[best] };
}

/** Each agent's place on the page, by the command line's name for it. */
const TD_INDEX = { q: 0, sarsa: 1, 'expected-sarsa': 2 };

const DESCRIBE = {
  edge: "along the cliff's edge",
  middle: 'by the middle row, one row further from the cliff',
  top: 'along the top row, far from the cliff',
  'no-goal': 'round in circles, never reaching the goal',
};

timingTest('three agents x 20 seeds race within a second without freezing the page', async (t) => {
  await withApp(t, LESSON, async ({ page, screenshot }) => {
    await waitForApp(page);
    assert.match(await page.locator('#cliff-status').innerText(),
      /^Ready: 3 agents x 20 seeds, 500 episodes each, epsilon 0.1, alpha 0.5, gamma 1, firm ground\./);
    const before = await canvasHash(page, 'cliff-chart');
    assert.match(await page.locator('#cliff-backend').innerText(), /^Training runs in Web Workers/);
    const { ms, longestFrame, midHash, mostWorkers } = await train(page);
    speedTarget(t, 'CliffWalking race in workers, 3 agents x 20 seeds x 500 episodes, wall time', ms, { target: 1000, sanity: 10_000, unit: 'ms' });
    speedTarget(t, 'CliffWalking race in workers, longest frame while racing', longestFrame, { target: 50, sanity: 500, unit: 'ms' });
    t.diagnostic(`workers alive at once: ${mostWorkers}`);
    assert.ok(mostWorkers >= 1, 'the race did not train in workers');
    await noWorkerLeft(page);
    // Redraws are throttled while racing, so a very fast race may not redraw half-way.
    t.diagnostic(`the chart redrew half-way through the race: ${midHash !== before}`);
    assert.notEqual(await canvasHash(page, 'cliff-chart'), before, 'the chart did not change');
    const status = await page.locator('#cliff-status').innerText();
    const mean = (name) => Number(status.match(new RegExp(`${name} (-\\d+(?:\\.\\d+)?)`))[1]);
    // Example 6.6: SARSA's online rewards beat Q-learning's, and Expected SARSA beats both.
    assert.match(status, /^Episode 500 of 500 for every run\./);
    assert.ok(mean('Q-learning') < mean('SARSA') && mean('SARSA') < mean('Expected SARSA'), status);
    assert.match(await page.locator('.cliff-grid').first().innerText(), /greedy paths of 20 seeds: 20 along the edge\./);
    // On the grids: Q-learning's path runs along row 3 (state 30, over the cliff's middle),
    // SARSA's along the top row (state 6); the cliff itself is drawn as the cliff.
    assert.ok(isPath(await cellPixel(page, 'cliff-grid-q', 30)), 'no path along the edge on Q-learning\'s grid');
    assert.ok(!isPath(await cellPixel(page, 'cliff-grid-q', 6)), 'a path on Q-learning\'s top row');
    assert.ok(isPath(await cellPixel(page, 'cliff-grid-sarsa', 6)), 'no path on SARSA\'s top row');
    const [r, g, b] = await cellPixel(page, 'cliff-grid-q', 38);
    assert.ok(r < 110 && g < 90 && b < 80, `the cliff is not dark: ${[r, g, b]}`);
    assert.equal(await page.getByRole('button', { name: 'Train' }).isDisabled(), true);
    await screenshot('raced');
    assert.deepEqual(await seriousAxeViolations(page), []);
  });
});

test('the race in workers gives the command line\'s numbers, and workers=0 the same pixels on the main thread', async (t) => {
  const query = '?lesson=cliffwalking&seed=9&seeds=6&episodes=300&epsilon=0.05';
  const results = [];
  for (const workers of [true, false]) {
    await withApp(t, `${query}${workers ? '' : '&workers=0'}`, async ({ page }) => {
      await waitForApp(page);
      const backendNote = await page.locator('#cliff-backend').innerText();
      if (workers) assert.match(backendNote, /^Training runs in Web Workers/);
      else assert.match(backendNote, /main thread, between frames, because the link says workers=0\./);
      const { ms, longestFrame, mostWorkers } = await train(page);
      t.diagnostic(`${workers ? 'workers' : 'workers=0'}: ${ms.toFixed(0)} ms, longest frame ${longestFrame.toFixed(1)} ms, workers at once ${mostWorkers}`);
      assert.equal(mostWorkers > 0, workers, `workers alive at once: ${mostWorkers}`);
      await noWorkerLeft(page);
      results.push(await raceResult(page));
    });
  }
  assert.deepEqual(results[0], results[1], 'the pool and the main thread drew different races');
  // The status line's means, from the command line's runs: each episode's mean over the seeds
  // in seed order, then the mean of the last 100 (as the page computes them, so the same floats).
  const status = results[0].status;
  for (const [algo, name] of [['q', 'Q-learning'], ['sarsa', 'SARSA'], ['expected-sarsa', 'Expected SARSA']]) {
    const runs = cliRuns(algo, { seed: 9, runs: 6, epsilon: 0.05, episodes: 300 });
    const means = runs[0].returns.map((_, e) => runs.reduce((sum, r) => sum + r.returns[e], 0) / runs.length);
    const tail = means.slice(-100);
    const cli = tail.reduce((a, b) => a + b, 0) / tail.length;
    const shown = Number(status.match(new RegExp(`${name} (-?\\d+\\.\\d)`))[1]);
    assert.ok(Math.abs(shown - cli) <= 0.05 + 1e-9, `${name}: the page shows ${shown}, the command line's runs give ${cli}`);
    const { kind, count } = majority(runs.map((run) => kindOf(run.greedy_path, run.greedy_return !== null)));
    assert.ok(results[0].captions[TD_INDEX[algo]].includes(`${count} `), `${results[0].captions[TD_INDEX[algo]]} vs the CLI's ${kind} x ${count}`);
  }
});

timingTest('the race in workers against the main thread (workers=0), three races each', async (t) => {
  const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
  for (const workers of [true, false]) {
    const name = workers ? 'in workers' : 'on the main thread (workers=0)';
    await withApp(t, `${LESSON}${workers ? '' : '&workers=0'}`, async ({ page }) => {
      await waitForApp(page);
      const races = [];
      for (let i = 0; i < 3; i += 1) {
        if (i > 0) await page.getByRole('button', { name: 'Reset' }).click();
        races.push(await train(page));
        await noWorkerLeft(page);
      }
      const line = races.map((r) => `${r.ms.toFixed(0)} ms (first episodes in after ${(r.firstMs ?? r.ms).toFixed(0)} ms, longest frame ${r.longestFrame.toFixed(1)} ms)`).join(', ');
      console.log(`[perf] CliffWalking race ${name}, 3 agents x 20 seeds, three races (the first with cold workers): ${line}`);
      t.diagnostic(line);
      speedTarget(t, `CliffWalking race ${name}, median of three, wall time`, median(races.map((r) => r.ms)), { target: 1000, sanity: 10_000, unit: 'ms' });
      speedTarget(t, `CliffWalking race ${name}, median of three, longest frame`, median(races.map((r) => r.longestFrame)), { target: 50, sanity: 500, unit: 'ms' });
    });
  }
});

test('no worker is left after Reset, new settings or leaving the lesson mid-race', async (t) => {
  // A long race (100 seeds x 2000 episodes), stopped part-way each time.
  await withApp(t, '?lesson=cliffwalking&seed=0&seeds=100&episodes=2000', async ({ page }) => {
    await waitForApp(page);
    const train = page.getByRole('button', { name: 'Train', exact: true });
    const startRace = async () => {
      await train.click();
      await page.waitForFunction(() => Number(document.documentElement.dataset.trainingWorkers ?? 0) > 0, null, { timeout: 5_000 });
    };
    await startRace();
    await page.getByRole('button', { name: 'Reset' }).click();
    assert.equal(await liveWorkers(page), 0, 'Reset left a worker');
    assert.match(await page.locator('#cliff-status').innerText(), /^Ready: /);
    // Pause keeps the workers (paused, to go on where they are); new settings end them.
    await startRace();
    await page.getByRole('button', { name: 'Pause', exact: true }).click();
    assert.ok(await liveWorkers(page) > 0, 'Pause ended the workers');
    // Step waits while the runs are in workers (this thread would first have to catch up).
    assert.equal(await page.getByRole('button', { name: 'Step', exact: true }).isDisabled(), true);
    await page.getByLabel('Seeds per agent').fill('50');
    await page.getByLabel('Seeds per agent').press('Tab');
    await page.waitForFunction(() => new URL(location.href).searchParams.get('seeds') === '50');
    assert.equal(await liveWorkers(page), 0, 'new settings left a worker');
    await startRace();
    await page.locator('nav.lesson-nav').getByRole('link', { name: 'Q-learning', exact: true }).click();
    await page.waitForSelector('.cliff-walking', { state: 'detached' });
    await noWorkerLeft(page);
  });
});

test('the guesses lock at Train and the answers are the runs\' own greedy paths', async (t) => {
  await withApp(t, '?lesson=cliffwalking&seed=42&seeds=10', async ({ page }) => {
    await waitForApp(page);
    // Guess with the keyboard: a radio is checked by Space.
    await page.getByRole('radio', { name: DESCRIBE.edge }).first().focus();
    await page.keyboard.press('Space');
    await page.locator('#guess-1-top').check();
    assert.equal(await page.locator('#cliff-answers p[data-agent]').count(), 0, 'no answer before training');
    const empty = await canvasHash(page, 'cliff-chart');
    await page.getByRole('button', { name: 'Step', exact: true }).click();
    assert.equal(await page.locator('#guess-2-middle').isDisabled(), true, 'the guesses lock once training starts');
    assert.equal(await page.locator('#cliff-progress').getAttribute('data-episodes'), '1');
    // The figure grows episode by episode: Step runs one more episode of every run.
    for (let i = 0; i < 19; i += 1) await page.getByRole('button', { name: 'Step', exact: true }).click();
    assert.equal(await page.locator('#cliff-progress').getAttribute('data-episodes'), '20');
    assert.match(await page.locator('#cliff-status').innerText(), /^Episode 20 of 500 for every run\./);
    const grown = await canvasHash(page, 'cliff-chart');
    assert.notEqual(grown, empty, 'twenty episodes drew no line');
    await train(page);
    const answers = await page.locator('#cliff-answers p[data-agent]').allInnerTexts();
    assert.equal(answers.length, 3);
    const captions = await page.locator('.cliff-grid > figcaption').allInnerTexts();
    for (const [i, algo] of ['q', 'sarsa', 'expected-sarsa'].entries()) {
      // The command line runs the same seeds natively: its greedy paths must be the page's.
      const { kind, count } = majority(cliPaths(algo, { seed: 42, runs: 10 }));
      assert.ok(answers[i].includes(`goes ${DESCRIBE[kind]} in ${count} of 10 runs.`), `${answers[i]} vs the CLI's ${kind} x ${count}`);
      assert.ok(captions[i].includes(`${count} `), `${captions[i]} lacks ${count}`);
    }
    assert.match(answers[0], /You guessed that: right\./);
    assert.match(answers[2], /You did not guess for this agent\./);
    // Reset: a fresh race from the same seeds, and the guesses open again.
    await page.getByRole('button', { name: 'Reset' }).click();
    assert.match(await page.locator('#cliff-status').innerText(), /^Ready: /);
    assert.equal(await page.locator('#cliff-progress').getAttribute('data-episodes'), '0');
    assert.equal(await page.locator('#guess-2-middle').isDisabled(), false);
    assert.equal(await page.locator('#guess-1-top').isChecked(), true, 'the guesses are kept');
  });
});

test('epsilon moves SARSA\'s path away from the cliff while Q-learning\'s keeps the edge', async (t) => {
  await withApp(t, LESSON, async ({ page, screenshot }) => {
    await waitForApp(page);
    const slider = page.getByLabel(/Exploration epsilon/);
    const sarsaCaptions = [];
    for (const epsilon of ['0', '0.01', '0.1']) {
      await slider.fill(epsilon);
      await page.waitForFunction((e) => new URL(location.href).searchParams.get('epsilon') === e, epsilon);
      assert.match(await page.locator('#cliff-status').innerText(), new RegExp(`epsilon ${epsilon.replace('.', '\\.')},`));
      await train(page);
      const captions = await page.locator('.cliff-grid > figcaption').allInnerTexts();
      assert.match(captions[0], /20 along the edge\./, `Q-learning at epsilon ${epsilon}`);
      sarsaCaptions.push(captions[1]);
      const { kind, count } = majority(cliPaths('sarsa', { seed: 0, runs: 20, epsilon: Number(epsilon) }));
      assert.ok((await page.locator('#cliff-answers p[data-agent="1"]').innerText()).includes(`goes ${DESCRIBE[kind]} in ${count} of 20 runs.`));
    }
    t.diagnostic(`SARSA by epsilon 0, 0.01, 0.1: ${sarsaCaptions.join(' | ')}`);
    assert.match(sarsaCaptions[0], /20 along the edge\./, 'with no exploration SARSA takes the edge too');
    assert.doesNotMatch(sarsaCaptions[1], /along the edge/, 'a little exploration already moves SARSA off the edge');
    assert.match(sarsaCaptions[2], /by the top row/);
    await screenshot('epsilon');
  });
});

test('slippery ground: sampled greedy episodes, the same as the command line\'s', async (t) => {
  await withApp(t, '?lesson=cliffwalking&seed=5&seeds=4', async ({ page }) => {
    await waitForApp(page);
    await page.getByLabel(/Slippery ground/).check();
    await page.waitForFunction(() => new URL(location.href).searchParams.get('slippery') === '1');
    assert.match(await page.locator('#cliff-status').innerText(), /slippery ground/);
    const { ms } = await train(page);
    t.diagnostic(`slippery race, 3 agents x 4 seeds: ${ms.toFixed(0)} ms`);
    assert.match(await page.locator('.cliff-widget').innerText(), /sampled with its run's seed/);
    const answers = await page.locator('#cliff-answers p[data-agent]').allInnerTexts();
    for (const [i, algo] of ['q', 'sarsa', 'expected-sarsa'].entries()) {
      const { kind, count } = majority(cliPaths(algo, { seed: 5, runs: 4, slippery: true }));
      assert.ok(answers[i].includes(`goes ${DESCRIBE[kind]} in ${count} of 4 runs.`), `${answers[i]} vs the CLI's ${kind} x ${count}`);
    }
  });
});

test('the URL\'s settings are checked, and the lesson opens with Example 6.6', async (t) => {
  await withApp(t, '?lesson=qlearning&seed=3&alpha=0.3', async ({ page }) => {
    await waitForApp(page);
    await page.getByRole('link', { name: /CliffWalking/ }).click();
    await page.waitForSelector('.cliff-walking');
    const q = new URL(page.url()).searchParams;
    assert.deepEqual(['alpha', 'gamma', 'episodes', 'slippery', 'epsilon', 'seeds', 'seed'].map((k) => q.get(k)),
      ['0.5', '1', '500', '0', '0.1', '20', '3']);
  });
  await withApp(t, '?lesson=cliffwalking&seed=1&epsilon=0.9&seeds=0&alpha=0.25', async ({ page }) => {
    await waitForApp(page);
    const notices = await page.locator('.notice').allInnerTexts();
    assert.ok(notices.some((n) => n.includes('epsilon="0.9" is not valid; using epsilon=0.1')), notices.join('\n'));
    assert.ok(notices.some((n) => n.includes('seeds="0" is not valid; using seeds=20')), notices.join('\n'));
    assert.match(await page.locator('#cliff-status').innerText(), /alpha 0\.25,/);
    await page.getByLabel('Seeds per agent').fill('500');
    await page.getByLabel('Seeds per agent').press('Tab');
    assert.match(await page.locator('#field-seeds-error').innerText(), /from 1 to 100/);
  });
});

test('the code panel holds the race in Python, and the download prints the command line\'s numbers', async (t) => {
  const query = '?lesson=cliffwalking&seed=7&seeds=2&episodes=120&epsilon=0.2';
  await withApp(t, query, async ({ page, screenshot }) => {
    await waitForApp(page);
    await page.locator('#cliff-code summary').click();
    await page.waitForSelector('#cliff-code pre.code');
    const code = await page.locator('#cliff-code pre.code').textContent();
    assert.match(code, /^EPISODES = 120\nALPHA = 0\.5\nEPSILON = 0\.2\nGAMMA = 1\.0\nSLIPPERY = False\nSEEDS = range\(7, 9\)$/m);
    assert.match(code, /gym\.make\("CliffWalking-v1", is_slippery=SLIPPERY\)/);
    // Nothing is lit while the runs have not finished.
    assert.equal(await page.locator('#cliff-code .code-line.active').count(), 0);
    assert.match(await page.locator('#cliff-code .code-values').innerText(), /No line is lit while the runs train/);
    await train(page);
    // After the race the summary line is lit with the means the page's status line shows.
    assert.match(await page.locator('#cliff-code .code-line.active').innerText(), /^print\(f"Mean sum of rewards over the last/);
    const status = await page.locator('#cliff-status').innerText();
    const pageMeans = status.match(/episodes: (.*)\.$/)[1];
    const values = await page.locator('#cliff-code .code-values').innerText();
    assert.match(pageMeans, /^Q-learning -?\d+\.\d, SARSA -?\d+\.\d, Expected SARSA -?\d+\.\d$/);
    assert.equal(values.replace(/^Line \d+: /, '').replaceAll(' = ', ' '), pageMeans, `${values} vs ${status}`);
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.locator('#cliff-code').getByRole('button', { name: 'Download as Python' }).click(),
    ]);
    assert.equal(download.suggestedFilename(), 'icepole-cliffwalking-firm-epsilon-0.2-alpha-0.5-gamma-1-120-episodes-seeds-7-8.py');
    const file = await download.path();
    const text = (await readFile(file)).toString();
    assert.ok(text.includes(code.trim()), 'the download is the script on screen');
    assert.match(text, /^EPSILON = 0\.2$/m);
    assert.doesNotMatch(text, /# @|\{\{/, 'the template markers are gone');
    await screenshot('code-panel');
    assert.deepEqual(await seriousAxeViolations(page), []);

    // Run the download on Gymnasium (the virtual environment scripts/check-python-exports.sh
    // makes) and compare seed 7 of each agent with the command line's run of the same settings.
    const python = path.join(repoRoot, '.venv-ref', 'bin', 'python');
    await t.test('the script prints the command line\'s runs', { skip: !existsSync(python) && 'no .venv-ref: run scripts/check-python-exports.sh once' }, () => {
      const out = execFileSync(python, [file], { encoding: 'utf8', timeout: 60_000 }).split('\n');
      for (const [algo, name] of [['q', 'Q-learning'], ['sarsa', 'SARSA'], ['expected-sarsa', 'Expected SARSA']]) {
        const [run] = cliRuns(algo, { seed: 7, runs: 1, epsilon: 0.2, episodes: 120 });
        const i = out.findIndex((line) => line.startsWith(`${name}, seed 7: `));
        assert.ok(i >= 0, `no line for ${name}, seed 7 in\n${out.join('\n')}`);
        const total = run.returns.reduce((a, b) => a + b, 0);
        const lastFive = `[${run.returns.slice(-5).join(', ')}]`;
        assert.ok(out[i].startsWith(`${name}, seed 7: sum of rewards over all 120 episodes ${total}, last five ${lastFive}, `), `${out[i]} vs the CLI's ${total}, ${lastFive}`);
        const ending = run.greedy_return === null ? 'never reaches the goal' : `return ${run.greedy_return}`;
        assert.equal(out[i + 1], `  greedy path, ${run.greedy_path.length - 1} moves, ${ending}: ${run.greedy_path.join(' ')}`);
      }
      assert.equal(out.at(-2), `Mean sum of rewards over the last 100 episodes: ${pageMeans}`);
    });
  }, { viewport: { width: 1280, height: 900 } });
  await withApp(t, query, async ({ page, screenshot }) => {
    await waitForApp(page);
    await page.locator('#cliff-code summary').click();
    await page.waitForSelector('#cliff-code pre.code');
    await train(page);
    const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
    assert.ok(overflow <= 0, `the page is ${overflow} px wider than the screen`);
    await screenshot('code-panel-phone');
  }, { viewport: { width: 375, height: 800 } });
});

for (const [name, options] of [
  ['phone', { viewport: { width: 360, height: 740 } }],
  ['dark', { colorScheme: 'dark' }],
  ['large', { viewport: { width: 2560, height: 1440 }, colorScheme: 'dark' }],
]) {
  test(`the CliffWalking lesson fits and reads on a ${name} screen`, async (t) => {
    await withApp(t, '?lesson=cliffwalking&seed=2&seeds=5', async ({ page, screenshot }) => {
      await waitForApp(page);
      await train(page);
      const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
      assert.ok(overflow <= 0, `the page is ${overflow} px wider than the screen`);
      await screenshot(name);
      assert.deepEqual(await seriousAxeViolations(page), []);
    }, options);
  });
}
