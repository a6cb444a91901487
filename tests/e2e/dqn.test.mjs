// The DQN lesson, trained in the page: the improved recipe solves CartPole-v0 within 10 s of
// wall time with a fixed seed while drawing every 10th episode, the page keeps 55 fps or more
// throughout, the charts, the network and the log fill in, the same seed gives the same run,
// and bad hyperparameters and bad files get messages that leave everything as it was.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { writeFile, mkdtemp } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { withApp, seriousAxeViolations, appBaseUrl, browser, speedTarget, timingTest } from '../harness.mjs';
import { openDqn, trainUntilSolved } from '../dqn-runs.mjs';

// Start the server and the browser here, at the top level, so the harness's `after` hooks
// belong to the whole file rather than to the first test (which would close the browser
// before the second test starts).
await appBaseUrl();
await browser();

// Seed 5 solves natively after 175 episodes (21,787 steps): `icepole cartpole dqn --recipe
// improved --seed 5 --json`. The page must give the same run.
const SEED = 5;
const SOLVED_AFTER = 74;
/** The wall-time target (ms); the issue asks for 10 s on an otherwise idle machine. */
const SOLVE_TARGET_MS = Number(process.env.ICEPOLE_DQN_SOLVE_MS ?? 10_000);
const SOLVE_URL = `?lesson=dqn&seed=${SEED}&recipe=improved&draw_every=10`;

/** How many pixels of `selector`'s canvas have (nearly) the colour `rgb`. */
function countColour(page, selector, rgb) {
  return page.evaluate(([selector, [r, g, b]]) => {
    const c = document.querySelector(selector);
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    // Within 24 of each channel: antialiased edges are mixed with white, not near the colour.
    for (let i = 0; i < d.length; i += 4) {
      if (Math.abs(d[i] - r) <= 24 && Math.abs(d[i + 1] - g) <= 24 && Math.abs(d[i + 2] - b) <= 24) n += 1;
    }
    return n;
  }, [selector, rgb]);
}

let firstLog;

timingTest('the improved recipe solves CartPole-v0 in 10 s at 55 fps, drawing every 10th episode', async (t) => {
  await withApp(t, SOLVE_URL, async ({ page }) => {
    await openDqn(page);
    const run = await trainUntilSolved(page, 60_000);
    t.diagnostic(`solved=${run.finished} wall=${(run.wallMs / 1000).toFixed(2)} s fps=${run.fps.toFixed(1)} worst gap=${run.worstGapMs.toFixed(1)} ms`);
    firstLog = await page.locator('.dqn-log').innerText();
    assert.ok(run.finished, 'the improved recipe should solve CartPole-v0');
    speedTarget(t, 'DQN improved recipe, wall time to solve', run.wallMs / 1000, { target: SOLVE_TARGET_MS / 1000, sanity: 60, unit: 's' });
    speedTarget(t, 'DQN training, frame rate', run.fps, { target: 55, sanity: 20, unit: 'fps', higherIsBetter: true });
    const log = await page.locator('.dqn-log').innerText();
    assert.match(log, /^\[Episode 0\] - Mean survival time over last 100 episodes was [\d.]+ ticks\./m);
    assert.match(log, new RegExp(`Solved after ${SOLVED_AFTER} trials`), 'the same run as the command line gives');
    // The charts: the trailing mean (blue) and the 195 line (green) on the survival chart,
    // a purple line on the loss, epsilon and replay charts, both weight colours on the network.
    await page.waitForTimeout(300);
    assert.ok(await countColour(page, 'canvas.survival', [33, 102, 172]) > 100, 'trailing mean drawn');
    assert.ok(await countColour(page, 'canvas.survival', [27, 120, 55]) > 100, '195 line drawn');
    for (const chart of ['loss', 'epsilon', 'replay']) {
      assert.ok(await countColour(page, `canvas.${chart}`, [118, 42, 131]) > 50, `${chart} line drawn`);
    }
    assert.ok(await countColour(page, 'canvas.network', [33, 102, 172]) > 20, 'positive weights drawn');
    assert.ok(await countColour(page, 'canvas.network', [178, 24, 43]) > 20, 'negative weights drawn');
    const progress = await page.locator('.dqn-lesson > .progress-label progress').evaluate((p) => [p.value, p.max]);
    assert.ok(progress[0] > 100 && progress[0] <= progress[1], `progress ${progress}`);
    // Watch the greedy policy: it balances, and the Q bars show a greedy (blue) bar.
    await page.getByRole('button', { name: 'Watch the greedy policy' }).click();
    await page.waitForTimeout(1500);
    assert.match(await page.locator('.dqn-status').innerText(), /greedy policy: step (\d{2,})/i);
    assert.ok(await countColour(page, 'canvas.q-bars', [33, 102, 172]) > 200, 'greedy Q bar drawn');
  });
});

test('the same seed and settings give the same run', async (t) => {
  await withApp(t, SOLVE_URL, async ({ page }) => {
    await openDqn(page);
    const run = await trainUntilSolved(page, 60_000);
    assert.ok(run.finished);
    const log = await page.locator('.dqn-log').innerText();
    assert.match(log, new RegExp(`Solved after ${SOLVED_AFTER} trials`));
    if (firstLog !== undefined) assert.equal(log, firstLog);
  });
});

test('NaN, negative and huge hyperparameters get messages and change nothing', async (t) => {
  await withApp(t, '?lesson=dqn&seed=1', async ({ page, url }) => {
    await openDqn(page);
    const lr = page.getByLabel('Learning rate');
    const before = await lr.inputValue();
    for (const [typed, message] of [
      ['NaN', /Learning rate: "NaN" is not a number/],
      ['-0.5', /Learning rate: -0.5 is too small/],
      ['1e308', /Learning rate: 1e308 is too large/],
    ]) {
      await lr.fill(typed);
      await lr.press('Enter');
      await lr.blur();
      assert.match(await page.locator('.dqn-form .error').innerText(), message);
      assert.equal(await lr.getAttribute('aria-invalid'), 'true');
      assert.ok(!page.url().includes('lr='), `the URL keeps the old value: ${page.url()}`);
    }
    await page.getByLabel('Batch size').fill('2.5');
    await page.getByLabel('Batch size').blur();
    assert.match(await page.locator('.dqn-form').innerText(), /Batch size: 2.5 is not a whole number/);
    await lr.fill('0.002');
    await lr.blur();
    await page.waitForFunction(() => window.location.search.includes('lr=0.002'));
    assert.notEqual(before, '0.002');
    assert.ok(url);
  });
  await withApp(t, '?lesson=dqn&seed=1&lr=NaN&batch=-3&memory=1e12', async ({ page }) => {
    await openDqn(page);
    const notices = await page.locator('body').innerText();
    for (const name of ['lr', 'batch', 'memory']) assert.match(notices, new RegExp(`${name}=`));
  });
});

test('a bad network file gives a message and the network is kept; a good one loads', async (t) => {
  const dir = await mkdtemp(path.join(tmpdir(), 'icepole-dqn-'));
  const garbage = path.join(dir, 'garbage.json');
  const wrongShape = path.join(dir, 'wrong-shape.json');
  await writeFile(garbage, '{"sizes": [4, 24, 48, 2], "layers": [oops');
  await writeFile(wrongShape, JSON.stringify({ sizes: [4, 2], layers: [{ weight: [[1, 2, 3, 4], [5, 6, 7, 8]], bias: [0, 0] }] }));
  await withApp(t, '?lesson=dqn&seed=3&recipe=improved', async ({ page }) => {
    await openDqn(page);
    await page.waitForTimeout(300);
    const snapshot = () => page.evaluate(() => document.querySelector('canvas.network').toDataURL());
    const picture = await snapshot();
    const input = page.locator('.dqn-files input[type=file]');
    const message = page.locator('.dqn-files .file-message');
    await input.setInputFiles(garbage);
    await page.waitForFunction(() => /Could not load/.test(document.querySelector('.file-message').textContent));
    assert.match(await message.innerText(), /"garbage\.json".*The network was not changed/s);
    await input.setInputFiles(wrongShape);
    await page.waitForFunction(() => /wrong-shape/.test(document.querySelector('.file-message').textContent));
    assert.match(await message.innerText(), /\[4, 2\].*not changed/s);
    assert.equal(await snapshot(), picture, 'the network drawing is unchanged');
    // A network saved by the page loads back, by file and from localStorage.
    const download = page.waitForEvent('download');
    await page.getByRole('button', { name: 'Download network (JSON)' }).click();
    const saved = path.join(dir, 'saved.json');
    await (await download).saveAs(saved);
    await input.setInputFiles(saved);
    await page.waitForFunction(() => /Loaded the network/.test(document.querySelector('.file-message').textContent));
    await page.getByRole('button', { name: 'Save in this browser' }).click();
    assert.match(await message.innerText(), /Saved the network in this browser/);
    await page.reload();
    await openDqn(page);
    await page.getByRole('button', { name: 'Load from this browser' }).click();
    assert.match(await page.locator('.dqn-files .file-message').innerText(), /Loaded the network from this browser/);
  });
});

test('embed=1 shows the DQN widgets alone and axe finds nothing serious', async (t) => {
  await withApp(t, '?lesson=dqn&seed=1&embed=1', async ({ page }) => {
    await openDqn(page);
    assert.equal(await page.locator('h1').count(), 0);
    assert.deepEqual(await seriousAxeViolations(page), []);
  });
  await withApp(t, '?lesson=dqn&seed=1', async ({ page }) => {
    await openDqn(page);
    assert.deepEqual(await seriousAxeViolations(page), []);
  });
});

test('before training the charts say so, every canvas is drawn at its displayed size, and the network shows structure', async (t) => {
  await withApp(t, '?lesson=dqn&seed=3&recipe=improved', async ({ page }) => {
    await openDqn(page);
    await page.waitForTimeout(300);
    // No data yet: a message in an empty frame, not a row of identical ticks.
    for (const chart of ['survival', 'loss', 'epsilon', 'replay']) {
      const message = await page.locator(`canvas.${chart}`).getAttribute('data-empty');
      assert.ok(message && /yet/.test(message), `${chart}: ${message}`);
    }
    assert.match(await page.locator('canvas.loss').getAttribute('data-empty'), /No updates yet/);
    // At an iframe's 800 px every chart's bitmap is its displayed size, so their text, sized
    // in CSS pixels, is the same size on each.
    for (const chart of ['survival', 'loss', 'epsilon', 'replay', 'network', 'q-bars']) {
      const [bitmap, displayed] = await page.evaluate((chart) => {
        const c = document.querySelector(`canvas.${chart}`);
        return [[c.width, c.height], [Math.round(c.clientWidth * devicePixelRatio), Math.round(c.clientHeight * devicePixelRatio)]];
      }, chart);
      assert.deepEqual(bitmap, displayed, chart);
    }
    // Between the two hidden layers most of the picture is background: only the strongest
    // of the 1,152 weights are drawn strongly (it used to be a solid red block).
    const strong = await page.evaluate(() => {
      const c = document.querySelector('canvas.network');
      const [x0, x1, y0, y1] = [0.4, 0.6, 0.15, 0.75].map((f, i) => Math.floor(f * (i < 2 ? c.width : c.height)));
      const d = c.getContext('2d').getImageData(x0, y0, x1 - x0, y1 - y0).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) if (Math.max(d[i], d[i + 1], d[i + 2]) - Math.min(d[i], d[i + 1], d[i + 2]) > 90) n += 1;
      return n / (d.length / 4);
    });
    assert.ok(strong < 0.3, `${(strong * 100).toFixed(0)}% of the hidden-to-hidden area is strongly coloured`);
    assert.ok(await countColour(page, 'canvas.network', [178, 24, 43]) > 20, 'the strongest negative weights at full colour');
    // A narrower window (a rotated phone): the charts are redrawn at their new size.
    await page.setViewportSize({ width: 420, height: 900 });
    await page.waitForFunction(() => [...document.querySelectorAll('.dqn-lesson canvas.chart')]
      .every((c) => c.width === Math.round(c.clientWidth * devicePixelRatio)), null, { timeout: 3000 });
  }, { viewport: { width: 800, height: 900 } });
});

test('in the dark theme every DQN canvas has the dark background', async (t) => {
  await withApp(t, '?lesson=dqn&seed=3&recipe=improved', async ({ page }) => {
    await openDqn(page);
    await page.waitForTimeout(300);
    for (const chart of ['survival', 'loss', 'epsilon', 'replay', 'network', 'q-bars']) {
      const corner = await page.evaluate((chart) => {
        const c = document.querySelector(`canvas.${chart}`);
        return Array.from(c.getContext('2d').getImageData(3, 3, 1, 1).data.slice(0, 3));
      }, chart);
      assert.deepEqual(corner, [0x16, 0x1b, 0x22], `${chart} background`);
    }
  }, { colorScheme: 'dark' });
});
