// Nothing a visitor types, pastes, links or loads can kill, freeze or mislead the app (issue 13):
// each case is tried as a careless or hostile visitor would, and after it the page must still
// answer within a frame budget and still work.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { withApp, waitForApp, noticesText, appBaseUrl, browser, timingTest } from '../harness.mjs';

await appBaseUrl();
await browser();

/** The longest gap between animation frames over the next `ms` milliseconds. */
const worstFrameGap = (page, ms = 1500) => page.evaluate((ms) => new Promise((resolve) => {
  const stamps = [];
  const tick = (t) => {
    stamps.push(t);
    if (t - stamps[0] < ms) requestAnimationFrame(tick);
    else resolve(Math.max(...stamps.slice(1).map((s, i) => s - stamps[i])));
  };
  requestAnimationFrame(tick);
}), ms);

/** How long the page takes to run a trivial script: a frozen main thread shows here. */
const answers = async (page) => {
  const t0 = Date.now();
  await page.evaluate(() => 1 + 1);
  return Date.now() - t0;
};

/** A frame budget for a 2-core machine shared with other work: a freeze is seconds. */
const FRAME_BUDGET_MS = 250;

const hugeMap = `S${'F'.repeat(49_999)}${','.repeat(49_999)}`;

timingTest('a huge typed map is refused with the limit, and the lake still works', async (t) => {
  await withApp(t, '?lesson=frozenlake&seed=1', async ({ page }) => {
    await waitForApp(page);
    await page.getByLabel('Map').selectOption('typed');
    await page.getByLabel(/^Rows/).fill(hugeMap);
    await page.getByRole('button', { name: 'Use map' }).click();
    assert.match(await page.locator('#typed-map-error').innerText(), /at most 64 rows; this one has 50000/);
    assert.ok(await answers(page) < FRAME_BUDGET_MS);
    // A 1000 x 1000 map is well formed but past the limit.
    const big = Array.from({ length: 1000 }, (_, r) => (r === 0 ? 'S' : 'F') + 'F'.repeat(998) + (r === 999 ? 'G' : 'F')).join(',');
    await page.getByLabel(/^Rows/).fill(big);
    await page.getByRole('button', { name: 'Use map' }).click();
    assert.match(await page.locator('#typed-map-error').innerText(), /at most 64 rows; this one has 1000/);
    assert.equal(new URL(page.url()).searchParams.get('map'), '4x4', 'the map in use did not change');
    await page.getByRole('button', { name: 'Step', exact: true }).click();
    assert.match(await page.locator('#lake-status').innerText(), /^Step 1\./);
  });
});

timingTest('the largest map the limits allow round-trips through the field and the link', async (t) => {
  const rows = Array.from({ length: 64 }, (_, r) => {
    const row = 'F'.repeat(64).split('');
    if (r === 0) row[0] = 'S';
    if (r === 63) row[63] = 'G';
    return row.join('');
  }).join(',');
  await withApp(t, '?lesson=qlearning&seed=2&slippery=0', async ({ page }) => {
    await waitForApp(page);
    await page.getByLabel('Map').selectOption('typed');
    await page.getByLabel(/^Rows/).fill(rows);
    await page.getByRole('button', { name: 'Use map' }).click();
    await page.waitForFunction((rows) => new URL(location.href).searchParams.get('map') === rows, rows);
    // A later edit of another setting is accepted with the long map in the link.
    await page.getByLabel('Learning rate alpha').fill('0.5');
    await page.getByLabel('Learning rate alpha').press('Tab');
    await page.waitForFunction(() => new URL(location.href).searchParams.get('alpha') === '0.5');
    assert.equal(await page.locator('.error[role="alert"]:not(:empty)').count(), 0);
    assert.ok(await worstFrameGap(page, 800) < FRAME_BUDGET_MS, 'the 64 x 64 lake keeps the page responsive');
  });
});

timingTest('gamma 1 on a long slippery lake: the optimum is searched in slices and says it is an estimate', async (t) => {
  const map = `S${'F'.repeat(62)}G,${'H'.repeat(64)}`;
  await withApp(t, `?lesson=qlearning&seed=3&slippery=1&gamma=1&map=${map}`, async ({ page }) => {
    await waitForApp(page);
    const gap = await worstFrameGap(page, 2000);
    t.diagnostic(`worst frame gap while value iteration runs: ${gap.toFixed(0)} ms`);
    assert.ok(gap < FRAME_BUDGET_MS, `a frame waited ${gap.toFixed(0)} ms`);
    await page.waitForFunction(() => /Optimum \(expected discounted return\)/.test(document.getElementById('q-summary').textContent), null, { timeout: 30_000 });
    await page.getByRole('button', { name: 'Reset' }).click();
    assert.ok(await answers(page) < FRAME_BUDGET_MS, 'Reset does not recompute the optimum');
    await page.getByRole('button', { name: 'Step', exact: true }).click();
    assert.match(await page.locator('#q-update').innerText(), /Episode 1, step 1/);
  });
});

timingTest('gamma 1 on the never-ending MDP says there is no finite value, at once', async (t) => {
  await withApp(t, '?lesson=mdp&seed=4&gamma=1', async ({ page }) => {
    await waitForApp(page);
    assert.ok(await worstFrameGap(page, 800) < FRAME_BUDGET_MS);
    assert.match(await page.locator('#mdp-values').innerText(), /cannot run/);
    await page.getByRole('button', { name: 'Step', exact: true }).click();
    assert.match(await page.locator('#mdp-status').innerText(), /^From s0/);
  });
});

test('a repeated key: the notice names the value in use', async (t) => {
  await withApp(t, '?lesson=qlearning&alpha=0.5&alpha=2&seed=5&seed=x', async ({ page }) => {
    await waitForApp(page);
    const text = await noticesText(page);
    assert.match(text, /alpha="2" is not valid; using alpha=0\.5/);
    assert.match(text, /seed="x" is not valid; using seed=5/);
    assert.equal(new URL(page.url()).searchParams.get('alpha'), '0.5');
    assert.equal(new URL(page.url()).searchParams.get('seed'), '5');
  });
});

test('downloads are Blob URLs; imports past the limit and damaged stored runs are reported', async (t) => {
  await withApp(t, '?lesson=qlearning&seed=6&slippery=0&episodes=300', async ({ page }) => {
    await waitForApp(page);
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.getByRole('button', { name: 'Export returns (CSV)' }).click(),
    ]);
    assert.match(download.url(), /^blob:/);
    assert.equal((await readFile(await download.path())).toString().split('\n')[0], 'episode,return,moving_average_50');
    const input = page.getByLabel('Import a Q-table (JSON)');
    await input.setInputFiles({ name: 'huge.json', mimeType: 'application/json', buffer: Buffer.alloc(2 * 1024 * 1024, 32) });
    await page.waitForFunction(() => /Nothing was imported/.test(document.getElementById('q-import-message').textContent));
    assert.match(await page.locator('#q-import-message').innerText(), /at most 1\.0 MB/);
    // A damaged stored run, in a browser that keeps the learner's work: reported, left in place.
    await page.evaluate(() => {
      localStorage.setItem('icepole.keep-settings', '1');
      localStorage.setItem('icepole.qlearning.v1', '{"key": broken');
    });
    await page.reload();
    await waitForApp(page);
    assert.match(await page.locator('#q-unreadable').innerText(), /could not be read/);
    assert.equal(await page.evaluate(() => localStorage.getItem('icepole.qlearning.v1')), '{"key": broken');
  });
});

test('a half-typed number survives the page redrawing around it', async (t) => {
  // Yew writes each input's rendered value back at every render: a field rendered from its
  // committed value lost what was being typed whenever anything else redrew the page.
  await withApp(t, '?lesson=dqn&seed=5&recipe=improved', async ({ page }) => {
    await waitForApp(page);
    await page.locator('#seeds-count').fill('4');
    // The lesson's own run redraws the lesson while the field waits, and so does a resize.
    await page.getByRole('button', { name: 'Train', exact: true }).click();
    await page.setViewportSize({ width: 1100, height: 800 });
    await page.waitForTimeout(1000);
    assert.equal(await page.locator('#seeds-count').inputValue(), '4', 'still as typed');
    await page.locator('.dqn-lesson .controls button').first().click(); // pause the run
    await page.locator('#seeds-count').press('Enter');
    await page.getByRole('button', { name: 'Train 4 seeds of each recipe', exact: true }).waitFor();
    await page.locator('#seeds-count').fill('0');
    await page.locator('#seeds-count').press('Tab');
    assert.match(await page.locator('#seeds-count-error').innerText(), /Seeds of each recipe/);
    assert.equal(await page.locator('#seeds-count').inputValue(), '0', 'the refused value stays beside its message');
    // The field says it is refused, and which message says why.
    assert.equal(await page.locator('#seeds-count').getAttribute('aria-invalid'), 'true');
    assert.equal(await page.locator('#seeds-count').getAttribute('aria-describedby'), 'seeds-count-error');
    await page.locator('#seeds-count').fill('3');
    await page.locator('#seeds-count').press('Tab');
    assert.equal(await page.locator('#seeds-count-error').count(), 0);
    assert.equal(await page.locator('#seeds-count').getAttribute('aria-invalid'), null);
  });
});

test("the comparison's seed count out of range is refused with its range, not clamped", async (t) => {
  await withApp(t, '?lesson=qlearning&seed=3', async ({ page }) => {
    await waitForApp(page);
    const field = page.locator('#compare-seeds');
    await field.fill('25');
    await field.press('Tab');
    assert.match(await page.locator('#compare-seeds-error').innerText(),
      /^Seeds per side: the number of seeds per side may be at most 20, not 25\.$/);
    assert.equal(await field.getAttribute('aria-invalid'), 'true');
    assert.equal(await field.inputValue(), '25', 'the refused value stays beside its message');
    // Compare still says, and would run, the last count it took.
    await page.getByRole('button', { name: 'Compare 5 seeds of each', exact: true }).waitFor();
    await field.fill('0');
    await field.press('Tab');
    assert.match(await page.locator('#compare-seeds-error').innerText(), /must be at least 1, not 0/);
    await field.fill('3');
    await field.press('Tab');
    await page.getByRole('button', { name: 'Compare 3 seeds of each', exact: true }).waitFor();
    assert.equal(await page.locator('#compare-seeds-error').count(), 0);
    assert.equal(await field.getAttribute('aria-invalid'), null);
  });
});
