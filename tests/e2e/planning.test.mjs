// The planning lesson: value and policy iteration one sweep per press or played, V as a heat
// map with numbers (and on the MDP's diagram), the greedy policy, a chosen cell's backup that
// predicts the next sweep, the chart of largest changes, where policy iteration's policy stops
// changing, and what gamma = 1 comes to.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { withApp, waitForApp, seriousAxeViolations, appBaseUrl, browser, speedTarget, timingTest, canvasHash } from '../harness.mjs';

// Start the server and the browser at the top level, so their `after` hooks close them when
// the whole file is done rather than after the first test.
await appBaseUrl();
await browser();

const SLIPPERY = '?lesson=planning&seed=0&map=4x4&slippery=1&gamma=0.95';
const FIRM = '?lesson=planning&seed=0&map=4x4&slippery=0&gamma=0.95';

const step = (page) => page.getByRole('button', { name: 'Step', exact: true }).click();
const status = (page) => page.locator('#plan-status').innerText();

/** Clicks the centre of `state`'s cell on a square `n x n` grid canvas. */
async function clickCell(page, state, n) {
  const box = await page.locator('#plan-grid').boundingBox();
  const cell = box.width / n;
  await page.locator('#plan-grid').click({ position: { x: (state % n + 0.5) * cell, y: (Math.floor(state / n) + 0.5) * cell } });
}

/** The value table's numbers, row by row (opening the table). */
async function valueTable(page) {
  if (!(await page.locator('details.plan-values').getAttribute('open'))) {
    await page.locator('details.plan-values summary').click();
  }
  return page.locator('#plan-values tr').evaluateAll((rows) => rows.map((r) => [...r.cells].map((c) => c.textContent)));
}

/** Clicks Run to the end and resolves to the wall time until the planning has ended. */
async function runToTheEnd(page) {
  const t0 = Date.now();
  await page.getByRole('button', { name: 'Run to the end' }).click();
  await page.waitForFunction(() => document.getElementById('plan-status').dataset.finished === 'true', null, { timeout: 60_000 });
  return Date.now() - t0;
}

test('a cell\'s backup, worked out in numbers, is what the next sweep gives it', async (t) => {
  await withApp(t, SLIPPERY, async ({ page, screenshot }) => {
    await waitForApp(page);
    assert.match(await status(page), /^Ready: value iteration on the 4 x 4 lake, slippery, with gamma 0\.95\./);
    const chart = await canvasHash(page, 'plan-chart');
    for (let i = 0; i < 5; i += 1) await step(page);
    assert.equal(await page.locator('#plan-status').getAttribute('data-sweeps'), '5');
    assert.notEqual(await canvasHash(page, 'plan-chart'), chart, 'the chart did not change');
    // Row 4, column 3: next to the goal.
    const grid = await canvasHash(page, 'plan-grid');
    await clickCell(page, 14, 4);
    assert.notEqual(await canvasHash(page, 'plan-grid'), grid, 'the picked cell is not outlined');
    assert.match(await page.locator('#plan-backup-title').innerText(), /^Backup: V\(row 4, column 3\) = [\d.]+ now$/);
    assert.equal(await page.locator('#plan-backup tbody tr').count(), 4, 'one row per action');
    assert.equal(await page.locator('#plan-backup tbody tr').first().locator('span').count(), 3, 'three outcomes on slippery ice');
    const best = Number(await page.locator('#plan-backup tr.best').getAttribute('data-q'));
    assert.match(await page.locator('#plan-backup-result').innerText(), new RegExp(`to the largest q: ${best.toFixed(4)} `));
    await step(page);
    const table = await valueTable(page);
    assert.equal(table[3][2], best.toFixed(4), 'the next sweep did not give the backup\'s value');
    assert.match(await page.locator('#plan-grid').getAttribute('aria-label'), new RegExp(`Selected: row 4, column 3, V = ${best.toFixed(4)}\\.`));
    // The arrow keys move the selection while the grid has focus.
    await page.locator('.value-canvas').focus();
    await page.keyboard.press('ArrowLeft');
    assert.equal(await page.locator('#plan-cell').inputValue(), '13');
    await page.keyboard.press('ArrowUp');
    assert.match(await page.locator('#plan-backup-title').innerText(), /V\(row 3, column 2\)/);
    await screenshot('backup');
    assert.deepEqual(await seriousAxeViolations(page), []);
  });
});

test('value iteration runs to the optimum; on slippery ice its policy settles long before its values', async (t) => {
  await withApp(t, FIRM, async ({ page }) => {
    await waitForApp(page);
    const ms = await runToTheEnd(page);
    t.diagnostic(`value iteration to convergence on the firm 4x4 lake: ${ms} ms`);
    // Six moves to the goal on firm ice: the reward of 1 comes at t = 5.
    assert.match(await status(page), new RegExp(`^Converged after \\d+ sweeps: .* V\\(the start\\) = ${(0.95 ** 5).toFixed(4)}\\.$`));
    assert.equal(await page.getByRole('button', { name: 'Step', exact: true }).isDisabled(), true);
    // The heat map: the cell beside the goal (V = 0.95) is drawn darker than the start
    // (V = 0.95^5), sampled left of the arrow and above the number.
    const shade = (state) => page.evaluate((state) => {
      const c = document.getElementById('plan-grid');
      const size = c.width / 4;
      const d = c.getContext('2d').getImageData(Math.floor((state % 4 + 0.12) * size), Math.floor((Math.floor(state / 4) + 0.5) * size), 1, 1).data;
      return d[0] + d[1] + d[2];
    }, state);
    assert.ok(await shade(14) < await shade(0), 'the higher value is not the stronger colour');
  });
  await withApp(t, SLIPPERY, async ({ page }) => {
    await waitForApp(page);
    await runToTheEnd(page);
    const sweeps = Number((await status(page)).match(/^Converged after (\d+) sweeps/)[1]);
    const settled = Number((await page.locator('#plan-callout').innerText()).match(/last changed at sweep (\d+);/)[1]);
    assert.ok(settled < sweeps / 2, `the policy settled at ${settled} of ${sweeps}`);
    assert.match(await page.locator('#plan-chart').getAttribute('aria-label'), new RegExp(`${sweeps} sweeps`));
  });
});

test('policy iteration calls out where its policy stopped changing, and agrees with value iteration', async (t) => {
  await withApp(t, FIRM, async ({ page, screenshot }) => {
    await waitForApp(page);
    await page.getByLabel('Method').selectOption('policy');
    await page.waitForFunction(() => new URL(location.href).searchParams.get('method') === 'policy');
    assert.match(await status(page), /starting from the policy Left everywhere/);
    // Step until the first improvement, which outlines the cells it changed.
    let text = '';
    for (let i = 0; i < 2000 && !/^Improvement 1 /.test(text); i += 1) {
      await step(page);
      text = await status(page);
    }
    assert.match(text, /^Improvement 1 changed the action in \d+ states? \(outlined\)/);
    await runToTheEnd(page);
    text = await status(page);
    const [, sweeps, improvements] = text.match(/^Stable after (\d+) sweeps and (\d+) improvements/).map(Number);
    const callout = await page.locator('#plan-callout').innerText();
    const [, k, after, confirming, last] = callout
      .match(/stopped changing at improvement (\d+) \(after sweep (\d+)\): the (\d+) evaluation sweeps after it only confirmed its values, and improvement (\d+) changed nothing/)
      .map(Number);
    assert.deepEqual([last, k + 1, after + confirming], [improvements, improvements, sweeps], callout);
    assert.match(text, new RegExp(`V\\(the start\\) = ${(0.95 ** 5).toFixed(4)}\\.$`));
    assert.match(await page.locator('#plan-chart').getAttribute('aria-label'), new RegExp(`${improvements} improvements marked`));
    await screenshot('policy-iteration');
  });
});

test('Play sweeps at the chosen speed and Pause stops it', async (t) => {
  await withApp(t, `${SLIPPERY}&speed=20`, async ({ page }) => {
    await waitForApp(page);
    await page.getByRole('button', { name: 'Play' }).click();
    await page.waitForFunction(() => Number(document.getElementById('plan-status').dataset.sweeps) >= 4);
    await page.getByRole('button', { name: 'Pause' }).click();
    const frozen = await page.locator('#plan-status').getAttribute('data-sweeps');
    await page.waitForTimeout(600);
    assert.equal(await page.locator('#plan-status').getAttribute('data-sweeps'), frozen);
    await page.getByRole('button', { name: 'Reset' }).click();
    assert.equal(await page.locator('#plan-status').getAttribute('data-sweeps'), '0');
  });
});

test('the three-state MDP: values on the diagram and the backup of the state chosen', async (t) => {
  await withApp(t, '?lesson=planning&seed=0&gamma=0.9', async ({ page, screenshot }) => {
    await waitForApp(page);
    await page.getByLabel('Plan on').selectOption('mdp');
    await page.waitForSelector('.plan-diagram .mdp-diagram');
    assert.equal(await page.locator('.mdp-diagram .value').count(), 3);
    assert.equal(await page.locator('.mdp-diagram .choice.greedy').count(), 0, 'no policy before the first sweep');
    await page.getByLabel(/Backup of state/).fill('1');
    await page.getByLabel(/Backup of state/).press('Tab');
    assert.match(await page.locator('#plan-backup-title').innerText(), /V\(s1\)/);
    const best = Number(await page.locator('#plan-backup tr.best').getAttribute('data-q'));
    await step(page);
    assert.equal(await page.locator('.mdp-diagram .choice.greedy').count(), 3);
    assert.match(await page.locator('.plan-diagram figcaption').innerText(), new RegExp(`V\\(s1\\) = ${best.toFixed(4)}`));
    await runToTheEnd(page);
    assert.match(await status(page), /^Converged after \d+ sweeps/);
    await screenshot('mdp');
    assert.deepEqual(await seriousAxeViolations(page), []);
  });
});

timingTest('gamma = 1: the core converges, refuses, or runs out of budget, and the page says which', async (t) => {
  await withApp(t, '?lesson=planning&seed=0&problem=mdp&gamma=1', async ({ page }) => {
    await waitForApp(page);
    assert.match(await status(page), /^The core refuses to plan here: with gamma = 1 the sum of rewards has no end here/);
    assert.equal(await page.getByRole('button', { name: 'Step', exact: true }).isDisabled(), true);
    await page.getByLabel('Method').selectOption('policy');
    await runToTheEnd(page);
    assert.match(await status(page), /^Policy iteration stops after \d+ sweeps, keeping the policy it had: the improved policy's sum of rewards would have no end/);
  });
  await withApp(t, '?lesson=planning&seed=0&map=4x4&slippery=0&gamma=1', async ({ page }) => {
    await waitForApp(page);
    await runToTheEnd(page);
    assert.match(await status(page), /^Converged after \d+ sweeps: .* V\(the start\) = 1\.0000\.$/);
  });
  // A slippery corridor as long as a map may be, over a row of holes: a random walk to the goal.
  const map = `S${'F'.repeat(62)}G,${'H'.repeat(64)}`;
  await withApp(t, `?lesson=planning&seed=0&map=${map}&slippery=1&gamma=1`, async ({ page, screenshot }) => {
    await waitForApp(page);
    const ms = await runToTheEnd(page);
    speedTarget(t, 'planning to the work budget (5 x 10^7 backups) on the page', ms, { target: 3000, sanity: 60_000, unit: 'ms' });
    // 63 ice states with 4 actions of 3 outcomes, 65 terminal states with 4 of 1.
    const budget = Math.floor(50_000_000 / (63 * 4 * 3 + 65 * 4));
    assert.match(await status(page), new RegExp(`^Out of budget after ${budget} sweeps .* so these values are an estimate, not converged\\.`));
    assert.equal(await page.locator('#plan-values').count(), 0, 'no number table for a map this wide');
    await screenshot('budget');
  });
});

test('the URL keeps the method and the problem, and checks them', async (t) => {
  await withApp(t, '?lesson=planning&seed=4&method=policy&problem=mdp&gamma=0.5', async ({ page }) => {
    await waitForApp(page);
    assert.equal(await page.getByLabel('Method').inputValue(), 'policy');
    assert.match(await status(page), /^Ready: policy iteration on the three-state MDP, with gamma 0\.5, starting from the policy a0 everywhere/);
  });
  await withApp(t, '?lesson=planning&seed=4&method=monte-carlo&problem=chess', async ({ page }) => {
    await waitForApp(page);
    const notices = await page.locator('.notice').allInnerTexts();
    assert.ok(notices.some((n) => n.includes('method="monte-carlo" is not valid; using method=value')), notices.join('\n'));
    assert.ok(notices.some((n) => n.includes('problem="chess" is not valid; using problem=lake')), notices.join('\n'));
    const q = new URL(page.url()).searchParams;
    assert.deepEqual([q.get('method'), q.get('problem')], ['value', 'lake']);
  });
});

/** Opens the code panel and waits for its script. */
async function openCode(page) {
  await page.locator('#plan-code summary').click();
  await page.waitForSelector('#plan-code pre.code');
}
const litLine = (page) => page.locator('#plan-code .code-line.active').innerText();
const codeValues = (page) => page.locator('#plan-code .code-values').innerText();

test('the code panel lights the line of each step with the numbers the page shows, and downloads the script', async (t) => {
  await withApp(t, SLIPPERY, async ({ page, screenshot }) => {
    await waitForApp(page);
    await openCode(page);
    assert.match(await litLine(page), /V = np\.zeros\(n_states\)/);
    assert.match(await codeValues(page), /V = 0 everywhere/);
    for (let i = 0; i < 3; i += 1) await step(page);
    // Picking a cell lights one state's backup, with the q of each action the backup panel shows.
    await clickCell(page, 14, 4);
    assert.match(await litLine(page), /q = \[backup\(V, s, a\)/);
    const qs = await page.locator('#plan-backup tbody tr').evaluateAll((rows) => rows.map((r) => Number(r.dataset.q).toFixed(4)));
    assert.match(await codeValues(page), new RegExp(`s = 14, q = \\[${qs.join(', ')}\\]`));
    // Step lights the sweep, with its number, its largest change and that state's new value.
    await step(page);
    assert.match(await litLine(page), /value_iteration_sweep\(V\)/);
    const best = Math.max(...qs.map(Number)).toFixed(4);
    const values = await codeValues(page);
    const change = (await status(page)).match(/^Sweep 4: the largest change was ([\d.e-]+)\./)[1];
    assert.match(values, new RegExp(`sweep = 4, delta = ${change}, s = 14, q = \\[${qs.join(', ')}\\], V\\[s\\] = ${best}`));
    assert.equal((await valueTable(page))[3][2], best);
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.locator('#plan-code').getByRole('button', { name: 'Download as Python' }).click(),
    ]);
    assert.equal(download.suggestedFilename(), 'icepole-planning-value-4x4-slippery-gamma-0.95.py');
    const text = (await readFile(await download.path())).toString();
    assert.match(text, /env = gym\.make\("FrozenLake-v1", desc=\["SFFF", "FHFH", "FFFH", "HFFG"\], is_slippery=True\)/);
    assert.match(text, /^METHOD = "value" .*\nGAMMA = 0\.95$/m);
    assert.doesNotMatch(text, /# @|\{\{/, 'the template markers are gone');
    await screenshot('code-panel');
    assert.deepEqual(await seriousAxeViolations(page), []);
  });
  await withApp(t, `${FIRM}&method=policy`, async ({ page }) => {
    await waitForApp(page);
    await openCode(page);
    await step(page);
    assert.match(await litLine(page), /evaluation_sweep\(V, policy\)/);
    assert.match(await codeValues(page), /sweep = 1, delta = [\d.e-]+, s = 0, policy\[s\] = 0, V\[s\] = 0\.0000/);
    let text = '';
    for (let i = 0; i < 2000 && !/^Improvement 1 /.test(text); i += 1) {
      await step(page);
      text = await status(page);
    }
    const count = Number(text.match(/^Improvement 1 changed the action in (\d+) state/)[1]);
    assert.match(await litLine(page), /improve\(V, policy\)/);
    const changed = (await codeValues(page)).match(/improvement = 1, changed = \[([\d, ]*)\]/)[1];
    assert.equal(changed.split(', ').length, count, changed);
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.locator('#plan-code').getByRole('button', { name: 'Download as Python' }).click(),
    ]);
    assert.equal(download.suggestedFilename(), 'icepole-planning-policy-4x4-firm-gamma-0.95.py');
    assert.match((await readFile(await download.path())).toString(), /is_slippery=False\)[\s\S]*^METHOD = "policy"/m);
  });
});

test('predict, then run: the reveal gives the improvements and sweeps that the page\'s own runs show', async (t) => {
  await withApp(t, `${SLIPPERY}&method=policy`, async ({ page, screenshot }) => {
    await waitForApp(page);
    const prompt = page.locator('#plan-improvements-prompt');
    await prompt.scrollIntoViewIfNeeded();
    assert.equal(await page.locator('#plan-improvements-run').isDisabled(), true, 'no run before a guess');
    await page.getByLabel('100 or more').check();
    await page.locator('#plan-improvements-run').click();
    const answer = await page.locator('#plan-improvements-answer').innerText();
    const [, improvements] = answer.match(/Policy iteration made (\d+) improvements/).map(Number);
    const [, evaluations, valueSweeps] = answer.match(/(\d+) evaluation sweeps in all, .* the (\d+) sweeps value iteration needs/).map(Number);
    const expected = improvements < 10 ? 'Fewer than 10' : improvements < 100 ? '10 to 99' : '100 or more';
    assert.ok(answer.startsWith(expected === '100 or more' ? 'You predicted “100 or more”: right.'
      : `You predicted “100 or more”; the run says “${expected}”.`), answer);
    await screenshot('prediction');
    assert.deepEqual(await seriousAxeViolations(page), []);
    // The page's own runs, on the same lake, give the same numbers.
    await runToTheEnd(page);
    assert.match(await status(page), new RegExp(`^Stable after ${evaluations} sweeps and ${improvements} improvements`));
    await page.getByLabel('Method').selectOption('value');
    await runToTheEnd(page);
    assert.match(await status(page), new RegExp(`^Converged after ${valueSweeps} sweeps`));
  });
});

for (const [name, options] of [
  ['phone', { viewport: { width: 360, height: 740 } }],
  ['dark', { colorScheme: 'dark' }],
  ['large', { viewport: { width: 2560, height: 1440 }, colorScheme: 'dark' }],
]) {
  test(`the planning lesson fits and reads on a ${name} screen`, async (t) => {
    await withApp(t, `${SLIPPERY}&map=8x8`, async ({ page, screenshot }) => {
      await waitForApp(page);
      for (let i = 0; i < 12; i += 1) await step(page);
      const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
      assert.ok(overflow <= 0, `the page is ${overflow} px wider than the screen`);
      await screenshot(name);
      assert.deepEqual(await seriousAxeViolations(page), []);
    }, options);
  });
}
