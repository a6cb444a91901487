// Q-learning: train live and fast, the chart changes, a shared URL reproduces the run, the
// frame rate while drawing, persistence across a reload, export and import of the Q-table.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { withApp, waitForApp, seriousAxeViolations, appBaseUrl, browser, speedTarget, timingTest, canvasHash } from '../harness.mjs';

// Start the server and the browser at the top level, so their `after` hooks close them when
// the whole file is done rather than after the first test.
await appBaseUrl();
await browser();

const RUN = '?lesson=qlearning&seed=7&map=4x4&slippery=1&alpha=0.1&gamma=0.95&episodes=2000';

/** Clicks Fast and resolves to the wall time until every episode has run. */
async function trainFast(page, episodes) {
  return page.evaluate(async (episodes) => {
    const bar = document.getElementById('q-progress');
    const button = [...document.querySelectorAll('button')].find((b) => b.textContent === 'Fast');
    const t0 = performance.now();
    button.click();
    await new Promise((resolve) => {
      const check = () => (Number(bar.dataset.episodes) >= episodes ? resolve() : requestAnimationFrame(check));
      check();
    });
    return performance.now() - t0;
  }, episodes);
}

timingTest('fast mode trains 2000 episodes within half a second and the charts change', async (t) => {
  await withApp(t, RUN, async ({ page, screenshot }) => {
    await waitForApp(page);
    const before = await canvasHash(page, 'returns-chart');
    const ms = await trainFast(page, 2000);
    t.diagnostic(`2000 episodes in fast mode: ${ms.toFixed(0)} ms wall`);
    speedTarget(t, '2000 Q-learning episodes in fast mode, wall time', ms, { target: 500, sanity: 5000, unit: 'ms' });
    await page.waitForFunction(() => /2000 of 2000 episodes/.test(document.getElementById('q-summary').textContent));
    assert.notEqual(await canvasHash(page, 'returns-chart'), before, 'the return chart did not change');
    const summary = await page.locator('#q-summary').innerText();
    const counts = summary.match(/Goals per tenth: ([\d, ]+)\./)[1].split(', ').map(Number);
    assert.equal(counts.length, 10);
    assert.ok(counts[9] > counts[0], `no learning visible: ${counts}`);
    assert.match(await page.locator('#q-update').innerText(), /old Q[\s\S]*reward[\s\S]*max next Q[\s\S]*new Q/);
    await screenshot('trained');
    assert.deepEqual(await seriousAxeViolations(page), []);
  });
});

test('a shared URL reproduces the run exactly', async (t) => {
  const summaries = [];
  for (let i = 0; i < 2; i += 1) {
    await withApp(t, RUN.replace('slippery=1', 'slippery=0'), async ({ page }) => {
      await waitForApp(page);
      await page.getByRole('button', { name: 'Reset' }).click();
      await trainFast(page, 2000);
      summaries.push(await page.locator('#q-summary').innerText());
    });
  }
  assert.match(summaries[0], /2000 of 2000 episodes/);
  assert.equal(summaries[1], summaries[0]);
});

timingTest('training with drawing keeps 55 frames per second or more', async (t) => {
  await withApp(t, '?lesson=qlearning&seed=3&slippery=1&speed=1000&episodes=20000', async ({ page }) => {
    await waitForApp(page);
    await page.getByRole('button', { name: 'Train' }).click();
    const fps = await page.evaluate(() => new Promise((resolve) => {
      const stamps = [];
      const tick = (t) => {
        stamps.push(t);
        if (t - stamps[0] < 2000) requestAnimationFrame(tick);
        else resolve((stamps.length - 1) / ((t - stamps[0]) / 1000));
      };
      requestAnimationFrame(tick);
    }));
    t.diagnostic(`frame rate while training with drawing: ${fps.toFixed(1)} fps`);
    const episodes = Number(await page.locator('#q-progress').getAttribute('data-episodes'));
    assert.ok(episodes > 0, 'training did not advance');
    speedTarget(t, 'Q-learning training with drawing, frame rate', fps, { target: 55, sanity: 20, unit: 'fps', higherIsBetter: true });
    await page.getByRole('group', { name: 'Training' }).getByRole('button', { name: 'Pause' }).click();
  });
});

test('Step shows one update with its numbers on the grid and in words', async (t) => {
  await withApp(t, '?lesson=qlearning&seed=1&slippery=0', async ({ page }) => {
    await waitForApp(page);
    await page.getByRole('button', { name: 'Reset' }).click();
    await page.getByRole('button', { name: 'Step', exact: true }).focus();
    await page.keyboard.press('Enter');
    const text = await page.locator('#q-update').innerText();
    assert.match(text, /Episode 1, step 1: in row 1, column 1/);
    assert.equal(await page.locator('[data-field="old-q"]').innerText(), '0.0000');
    assert.equal(await page.locator('[data-field="new-q"]').innerText(), '0.0000');
  });
});

test('the trained table survives a reload only when kept; Reset and unkeeping forget it', async (t) => {
  await withApp(t, '?lesson=qlearning&seed=5&slippery=0&episodes=300', async ({ page }) => {
    const stored = () => page.evaluate(() => localStorage.getItem('icepole.qlearning.v1'));
    const savedOnce = () => page.waitForFunction(() => localStorage.getItem('icepole.qlearning.v1') !== null);
    await waitForApp(page);
    // A shared computer: the next student does not inherit this one's table. (The run is
    // saved as it finishes: wait for the summary, then a few frames.)
    await trainFast(page, 300);
    await page.waitForFunction(() => /300 of 300 episodes/.test(document.getElementById('q-summary').innerText));
    await page.evaluate(() => new Promise((done) => setTimeout(done, 200)));
    assert.equal(await stored(), null);
    await page.getByLabel('Keep my settings in this browser').check();
    await page.getByRole('button', { name: 'Reset' }).click();
    await trainFast(page, 300);
    await savedOnce();
    const summary = await page.locator('#q-summary').innerText();
    await page.reload();
    await waitForApp(page);
    assert.match(await page.locator('#q-origin').innerText(), /restored from your last visit/);
    assert.match(await page.locator('#q-summary').innerText(), /300 of 300 episodes/);
    assert.equal((await page.locator('#q-summary').innerText()).split('.')[1], summary.split('.')[1]);
    await page.getByRole('button', { name: 'Reset' }).click();
    await page.reload();
    await waitForApp(page);
    assert.equal(await page.locator('#q-origin').count(), 0);
    await trainFast(page, 300);
    await savedOnce();
    await page.getByLabel('Keep my settings in this browser').uncheck();
    assert.equal(await stored(), null);
  });
});

test('export the returns, chart and Q-table; import checks the file', async (t) => {
  await withApp(t, '?lesson=qlearning&seed=8&slippery=0&episodes=400', async ({ page }) => {
    await waitForApp(page);
    await trainFast(page, 400);
    const save = async (name) => {
      const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name }).click()]);
      return readFile(await download.path());
    };
    const csv = (await save('Export returns (CSV)')).toString();
    assert.equal(csv.split('\n')[0], 'episode,return,moving_average_50');
    assert.equal(csv.trim().split('\n').length, 401);
    const png = await save('Export chart (PNG)');
    assert.deepEqual([...png.subarray(1, 4)], [0x50, 0x4e, 0x47]);
    const json = (await save('Export Q-table (JSON)')).toString();
    assert.equal(JSON.parse(json).q.length, 16);

    const input = page.getByLabel('Import a Q-table (JSON)');
    const summary = await page.locator('#q-summary').innerText();
    const tryFile = async (name, text) => {
      const before = await page.locator('#q-import-message').textContent();
      await input.setInputFiles({ name, mimeType: 'application/json', buffer: Buffer.from(text) });
      await page.waitForFunction((before) => document.getElementById('q-import-message').textContent !== before, before);
      return page.locator('#q-import-message').innerText();
    };
    assert.match(await tryFile('broken.json', '{"format": "icepole-q-table", '), /Nothing was imported: the file is not a Q-table file/);
    const other = JSON.parse(json);
    other.map = 'SFFF,FHFH,FFFH,HFFF';
    assert.match(await tryFile('other.json', JSON.stringify(other)), /Nothing was imported: the table was learnt on the map SFFF,FHFH,FFFH,HFFF/);
    const short = JSON.parse(json);
    short.q[3] = [0, 0];
    assert.match(await tryFile('short.json', JSON.stringify(short)), /row 3 has 2 values, not 4/);
    assert.equal(await page.locator('#q-summary').innerText(), summary, 'a refused file changed the page');
    assert.match(await tryFile('good.json', json), /Imported the Q-table from good\.json/);
    assert.match(await page.locator('#q-origin').innerText(), /imported from good\.json/);
  });
});

test('several seeds, slippery and firm ice side by side', async (t) => {
  await withApp(t, '?lesson=qlearning&seed=1&episodes=1000', async ({ page, screenshot }) => {
    await waitForApp(page);
    const before = await canvasHash(page, 'band-firm');
    await page.getByLabel('Seeds per side').fill('4');
    await page.getByLabel('Seeds per side').press('Tab');
    await page.getByRole('button', { name: 'Compare' }).click();
    await page.waitForFunction(() => Number(document.getElementById('compare-progress').value) >= 1, null, { timeout: 20_000 });
    await page.waitForFunction(() => /Firm ice: 4 runs/.test(document.querySelector('.compare').textContent));
    assert.notEqual(await canvasHash(page, 'band-firm'), before);
    const text = await page.locator('.compare').innerText();
    const goals = (name) => Number(text.match(new RegExp(`${name}: 4 runs, on average ([\\d.]+) goals`))[1]);
    assert.ok(goals('Firm ice') > goals('Slippery ice'), text);
    await page.locator('.compare').scrollIntoViewIfNeeded();
    await screenshot('compare');
  });
});

timingTest('the comparison\'s charts fill in as its runs land, at 55 frames per second or more', async (t) => {
  // 20 seeds a side of 20,000 episodes on the 8x8 lake: each finished run redraws both bands.
  await withApp(t, '?lesson=qlearning&seed=3&map=8x8&episodes=20000', async ({ page }) => {
    await waitForApp(page);
    await page.getByLabel('Seeds per side').fill('20');
    await page.getByLabel('Seeds per side').press('Tab');
    await page.locator('.compare').getByRole('button', { name: 'Compare 20 seeds of each' }).click();
    const run = await page.evaluate(() => new Promise((resolve) => {
      const stamps = [];
      const tick = (now) => {
        stamps.push(now);
        if (document.querySelector('.compare').dataset.phase === 'running') return requestAnimationFrame(tick);
        const gaps = stamps.slice(1).map((s, i) => s - stamps[i]);
        resolve({ fps: gaps.length / ((now - stamps[0]) / 1000), worst: Math.max(...gaps), seconds: (now - stamps[0]) / 1000 });
      };
      requestAnimationFrame(tick);
    }));
    t.diagnostic(`comparison: ${run.seconds.toFixed(1)} s at ${run.fps.toFixed(1)} fps, worst frame gap ${run.worst.toFixed(0)} ms`);
    assert.match(await page.locator('.compare .side-by-side').innerText(), /Firm ice: 20 runs/);
    speedTarget(t, 'the Q-learning comparison with its live charts, frame rate', run.fps, { target: 55, sanity: 20, unit: 'fps', higherIsBetter: true });
  });
});

/** The canvas's bitmap size and its displayed (CSS content) size times the pixel ratio. */
const canvasSizes = (page, id) => page.evaluate((id) => {
  const c = document.getElementById(id);
  return {
    bitmap: [c.width, c.height],
    displayed: [Math.round(c.clientWidth * devicePixelRatio), Math.round(c.clientHeight * devicePixelRatio)],
    css: c.clientWidth,
  };
}, id);

test('the charts are drawn at their displayed size, and again after a resize', async (t) => {
  await withApp(t, RUN, async ({ page }) => {
    await waitForApp(page);
    await trainFast(page, 2000);
    await page.waitForFunction(() => /2000 of 2000 episodes/.test(document.getElementById('q-summary').textContent));
    for (const id of ['returns-chart', 'goals-chart', 'q-canvas']) {
      const { bitmap, displayed } = await canvasSizes(page, id);
      assert.deepEqual(bitmap, displayed, `${id}: a bitmap of ${bitmap} shown at ${displayed} device pixels`);
    }
    const wide = await canvasSizes(page, 'returns-chart');
    await page.setViewportSize({ width: 480, height: 900 });
    await page.waitForFunction((before) => document.getElementById('returns-chart').width !== before, wide.bitmap[0]);
    const narrow = await canvasSizes(page, 'returns-chart');
    assert.deepEqual(narrow.bitmap, narrow.displayed, 'redrawn at the new size');
    assert.ok(narrow.css < wide.css, `${narrow.css} CSS px after the resize, ${wide.css} before`);
    // The goal bars fill the axis: the tallest reaches the upper part of the chart (an axis
    // running to the bucket's 200 would leave bars of about 60 in its lower third).
    const tallest = await page.evaluate(() => {
      const c = document.getElementById('goals-chart');
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      for (let i = 0; i < d.length; i += 4) {
        if (Math.abs(d[i] - 0x2a) < 8 && Math.abs(d[i + 1] - 0x9d) < 8 && Math.abs(d[i + 2] - 0x8f) < 8) {
          return Math.floor(i / 4 / c.width) / c.height;
        }
      }
      return 1;
    });
    assert.ok(tallest < 0.4, `the tallest goal bar starts ${(tallest * 100).toFixed(0)}% down the chart`);
  }, { deviceScaleFactor: 2 });
});

test('in the dark theme the charts are dark too', async (t) => {
  await withApp(t, RUN, async ({ page }) => {
    await waitForApp(page);
    await trainFast(page, 2000);
    for (const id of ['returns-chart', 'goals-chart']) {
      const corner = await page.evaluate((id) => {
        const c = document.getElementById(id);
        return Array.from(c.getContext('2d').getImageData(2, 2, 1, 1).data.slice(0, 3));
      }, id);
      assert.deepEqual(corner, [0x16, 0x1b, 0x22], `${id} background`);
    }
  }, { colorScheme: 'dark' });
});
