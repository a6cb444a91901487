// The CartPole lesson: the learner pushes the cart with the arrow keys, a random agent plays
// (its episode lengths are charted and a seed replays them), the drawing keeps 55 fps, the
// 12-versus-15-degree note is there, embed=1 shows the widgets alone, and axe finds nothing
// serious.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { withApp, waitForApp, seriousAxeViolations, appBaseUrl, browser, speedTarget, timingTest } from '../harness.mjs';

// Start the server and the browser here, at the top level, so the harness's `after` hooks
// belong to the whole file rather than to the first test (which would close the browser
// before the second test starts).
await appBaseUrl();
await browser();

/** Opens the lesson and waits for its canvas. */
async function openCartPole(page) {
  await waitForApp(page);
  await page.waitForSelector('.cart-pole-canvas', { timeout: 5_000 });
}

/**
 * The RGB of the scene canvas at the scene point (x, y), in Gymnasium's pixels (the 660 x 400
 * scene): the canvas is drawn at its displayed size, so scene units are scaled to it.
 */
function pixelAt(page, x, y) {
  return page.evaluate(([x, y]) => {
    const c = document.querySelector('.cart-pole-canvas');
    const k = c.width / 660;
    return Array.from(c.getContext('2d').getImageData(Math.floor(x * k), Math.floor(y * k), 1, 1).data.slice(0, 3));
  }, [x, y]);
}

/** Frames per second over `ms` milliseconds, from requestAnimationFrame timestamps. */
export function measureFps(page, ms) {
  return page.evaluate((ms) => new Promise((resolve) => {
    const stamps = [];
    const tick = (t) => {
      stamps.push(t);
      if (t - stamps[0] < ms) requestAnimationFrame(tick);
      else {
        const gaps = stamps.slice(1).map((s, i) => s - stamps[i]);
        resolve({ fps: (stamps.length - 1) / ((t - stamps[0]) / 1000), worstGapMs: Math.max(...gaps) });
      }
    };
    requestAnimationFrame(tick);
  }), ms);
}

test('arrow keys push the cart and the read-out follows with units', async (t) => {
  await withApp(t, '?lesson=cartpole&seed=5', async ({ page }) => {
    await openCartPole(page);
    // The lesson's text is fetched after the lesson mounts.
    await page.waitForSelector('#lesson .lesson-text p', { timeout: 10_000 });
    assert.match(await page.locator('#lesson .lesson-text').innerText(), /15°[\s\S]*12°/);
    // Drawn nearly upright near x = 0: the pole's colour on the row 62 px above the axle.
    const row = [];
    for (let x = 300; x < 360; x += 1) row.push((await pixelAt(page, x, 230)).join(','));
    assert.ok(row.includes('202,152,101'), `no pole colour on row 230: ${row}`);
    await page.locator('.cart-pole-stage').focus();
    for (let i = 0; i < 8; i += 1) await page.keyboard.press('ArrowRight');
    const readout = await page.locator('.observation').innerText();
    assert.match(readout, /right \(action 1/);
    const velocity = Number(/Cart velocity ẋ\s*([+-][\d.]+) m\/s/.exec(readout)[1]);
    assert.ok(velocity > 0.5, `eight pushes right should move the cart right: ${readout}`);
    assert.match(readout, /rad \([+-][\d.]+°\)/);
    assert.match(await page.locator('.cart-pole-status').innerText(), /Step 8 /);
    // Pushing right tips the pole left; keep pushing until the episode ends.
    let status = '';
    for (let i = 0; i < 200 && !/ended after/.test(status); i += 1) {
      await page.keyboard.press('ArrowRight');
      status = await page.locator('.cart-pole-status').innerText();
    }
    assert.match(status, /ended after \d+ steps: the pole passed 12°/);
  });
});

test('a random agent fails fast, its lengths are charted, and the seed replays them', async (t) => {
  const summaries = [];
  for (const run of [1, 2]) {
    await withApp(t, '?lesson=cartpole&seed=42', async ({ page }) => {
      await openCartPole(page);
      await page.getByRole('button', { name: 'Run 100 episodes' }).click();
      const summary = await page.locator('.cart-pole-summary').innerText();
      assert.match(summary, /Episodes finished: 100\./);
      const mean = Number(/Mean length: ([\d.]+)/.exec(summary)[1]);
      assert.ok(mean > 12 && mean < 35, `a random agent lasts about 22 steps: ${mean}`);
      summaries.push(summary);
      // The chart is drawn by the next animation frame, which a loaded machine may delay.
      const greyPixels = () => {
        const c = document.querySelector('.cart-pole-lesson canvas.chart');
        const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
        let grey = 0;
        for (let i = 0; i < d.length; i += 4) if (d[i] === 150 && d[i + 1] === 150 && d[i + 2] === 150) grey += 1;
        return grey;
      };
      await page.waitForFunction(`(${greyPixels})() > 500`, null, { timeout: 5_000 }).catch(() => {});
      const bars = await page.evaluate(greyPixels);
      assert.ok(bars > 500, `the chart should show grey bars (${bars} px)`);
    });
  }
  assert.equal(summaries[0], summaries[1], 'the same seed gives the same episodes');
});

timingTest('the random agent plays at 50 Hz while drawing keeps 55 fps', async (t) => {
  await withApp(t, '?lesson=cartpole&seed=3', async ({ page }) => {
    await openCartPole(page);
    await page.getByRole('button', { name: 'Play random agent' }).click();
    const { fps } = await measureFps(page, 2000);
    speedTarget(t, 'CartPole random agent, frame rate', fps, { target: 55, sanity: 20, unit: 'fps', higherIsBetter: true });
    await page.getByRole('button', { name: 'Pause' }).click();
    const finished = Number(/Episodes finished: (\d+)/.exec(await page.locator('.cart-pole-summary').innerText())[1]);
    assert.ok(finished >= 1, `two seconds at 50 Hz finish a few random episodes (${finished})`);
  });
});

test('embed=1 shows the widgets alone and axe finds nothing serious', async (t) => {
  await withApp(t, '?lesson=cartpole&seed=1&embed=1', async ({ page }) => {
    await openCartPole(page);
    assert.equal(await page.locator('h1').count(), 0);
    assert.deepEqual(await seriousAxeViolations(page), []);
  });
  await withApp(t, '?lesson=cartpole&seed=1', async ({ page }) => {
    await openCartPole(page);
    assert.deepEqual(await seriousAxeViolations(page), []);
  });
});
