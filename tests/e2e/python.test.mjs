// The code panel beside each widget: the Python that does what the widget does, the line the
// widget just ran lit with the values it touched, and a download that is the very script the
// test command runs on Gymnasium (scripts/check-python-exports.sh).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { withApp, waitForApp, appBaseUrl, browser, seriousAxeViolations } from '../harness.mjs';

await appBaseUrl();
await browser();

/** Opens the panel and waits for its script. */
async function openPanel(page, id) {
  await page.locator(`#${id} summary`).click();
  await page.waitForSelector(`#${id} pre.code`);
}

test('FrozenLake: Step lights env.step with the values it returned', async (t) => {
  await withApp(t, '?lesson=frozenlake&seed=3&slippery=1', async ({ page }) => {
    await waitForApp(page);
    await openPanel(page, 'lake-code');
    assert.match(await page.locator('#lake-code .code-line.active').innerText(), /env\.reset\(seed=SEED\)/);
    await page.getByRole('button', { name: 'Step', exact: true }).click();
    const lit = await page.locator('#lake-code .code-line.active').innerText();
    assert.match(lit, /env\.step\(action\)/);
    const values = await page.locator('#lake-code .code-values').innerText();
    const status = await page.locator('#lake-status').innerText();
    assert.match(values, /action = \d, obs = \d+, reward = [01], terminated = (True|False), truncated = False/);
    // The panel's obs is where the page's agent stands.
    const obs = Number(values.match(/obs = (\d+)/)[1]);
    const label = await page.locator('#lake-canvas').getAttribute('aria-label');
    const [, row, col] = label.match(/row (\d+), column (\d+)/).map(Number);
    assert.equal(obs, (row - 1) * 4 + (col - 1), `${values} vs ${status}`);
    assert.deepEqual(await seriousAxeViolations(page), []);
  });
});

test('Q-learning: a step lights the update line with its numbers, and the download is the script', async (t) => {
  await withApp(t, '?lesson=qlearning&seed=4&slippery=0&episodes=300', async ({ page }) => {
    await waitForApp(page);
    await openPanel(page, 'q-code');
    await page.getByRole('button', { name: 'Step', exact: true }).click();
    assert.match(await page.locator('#q-code .code-line.active').innerText(), /Q\[s, a\] = \(1 - ALPHA\)/);
    const values = await page.locator('#q-code .code-values').innerText();
    const newQ = await page.locator('[data-field="new-q"]').innerText();
    assert.match(values, new RegExp(`Q\\[s, a\\] = [\\d.]+ -> ${newQ.replace('.', '\\.')}`));
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.locator('#q-code').getByRole('button', { name: 'Download as Python' }).click(),
    ]);
    const text = (await readFile(await download.path())).toString();
    assert.match(text, /^ALPHA = 0\.1\nGAMMA = 0\.95\nEPISODES = 300\nSEED = 4\n/m);
    assert.match(text, /is_slippery=False/);
    assert.doesNotMatch(text, /# @|\{\{/, 'the template markers are gone');
  });
});

test('MDP and CartPole: the panels follow their widgets', async (t) => {
  await withApp(t, '?lesson=mdp&seed=2', async ({ page }) => {
    await waitForApp(page);
    await openPanel(page, 'mdp-code');
    await page.getByRole('button', { name: 'Step', exact: true }).click();
    assert.match(await page.locator('#mdp-code .code-line.active').innerText(), /categorical_sample/);
    assert.match(await page.locator('#mdp-code .code-values').innerText(), /s = 0, a = [01], s1 = [0-2], r = /);
  });
  await withApp(t, '?lesson=cartpole&seed=2', async ({ page }) => {
    await waitForApp(page);
    await openPanel(page, 'cartpole-code');
    await page.getByRole('button', { name: 'Step', exact: true }).click();
    assert.match(await page.locator('#cartpole-code .code-line.active').innerText(), /env\.step\(action\)/);
    assert.match(await page.locator('#cartpole-code .code-values').innerText(), /obs = \[-?\d\.\d{3}, /);
  });
});

test('DQN: the panel is the recipe on screen, the learner\'s own settings included', async (t) => {
  await withApp(t, '?lesson=dqn&seed=6&recipe=improved&lr=0.002', async ({ page }) => {
    await waitForApp(page);
    await page.locator('#dqn-code').waitFor();
    await openPanel(page, 'dqn-code');
    const code = await page.locator('#dqn-code pre.code').innerText();
    assert.match(code, /Recipe: improved/);
    assert.match(code, /LEARNING_RATE = 0\.002\b/);
    assert.match(code, /EPSILON = "linear"/);
    assert.match(code, /env\.step\(action\)/);
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.locator('#dqn-code').getByRole('button', { name: 'Download as Python' }).click(),
    ]);
    assert.equal(download.suggestedFilename(), 'icepole-dqn-improved-seed-6.py');
    assert.doesNotMatch((await readFile(await download.path())).toString(), /# @|\{\{/);
  });
});

/** Records every text the panel's status line shows from now on. */
const recordStatus = (page, id) => page.evaluate((id) => {
  const status = document.querySelector(`#${id} .code-values`);
  window.seenStatus = [status.textContent];
  new MutationObserver(() => window.seenStatus.push(status.textContent))
    .observe(status, { childList: true, characterData: true, subtree: true });
}, id);

test('Q-learning comparison: each run is lit as its seed trains, then both sides\' means', async (t) => {
  await withApp(t, '?lesson=qlearning&seed=1&episodes=1000', async ({ page }) => {
    await waitForApp(page);
    await page.getByLabel('Seeds per side').fill('2');
    await page.getByLabel('Seeds per side').press('Tab');
    await openPanel(page, 'compare-code');
    assert.match(await page.locator('#compare-code .code-values').innerText(), /Press Compare/);
    await recordStatus(page, 'compare-code');
    await page.getByRole('button', { name: 'Compare' }).click();
    await page.waitForFunction(() => /Firm ice: 2 runs/.test(document.querySelector('.compare').textContent), null, { timeout: 20_000 });
    const seen = await page.evaluate(() => window.seenStatus);
    assert.ok(seen.some((s) => /name = "(Slippery|Firm) ice", seed = [12], (episodes run = \d+ of 1000|goals in the last tenth = \d+)/.test(s)),
      seen.join('\n'));
    assert.match(await page.locator('#compare-code .code-line.active').innerText(), /goals in the last tenth of each run/);
    // The means the panel shows are the ones under the charts.
    const values = await page.locator('#compare-code .code-values').innerText();
    const text = await page.locator('.compare .side-by-side').innerText();
    for (const side of ['Slippery ice', 'Firm ice']) {
      const mean = text.match(new RegExp(`${side}: 2 runs, on average ([\\d.]+) goals`))[1];
      assert.match(values, new RegExp(`mean for ${side} = ${mean.replace('.', '\\.')}\\b`), values);
    }
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.locator('#compare-code').getByRole('button', { name: 'Download as Python' }).click(),
    ]);
    assert.equal(download.suggestedFilename(), 'icepole-qlearning-compare-seeds-1-2.py');
    const script = (await readFile(await download.path())).toString();
    assert.match(script, /^EPISODES = 1000\nSEEDS = range\(1, 3\)\n/m);
    assert.doesNotMatch(script, /# @|\{\{/, 'the template markers are gone');
    assert.deepEqual(await seriousAxeViolations(page), []);
  });
});

test('DQN seeds: the seeds\' script lights each seed as it lands, with its solved-after', async (t) => {
  await withApp(t, '?lesson=dqn&seed=4&dqn_episodes=30', async ({ page }) => {
    await waitForApp(page);
    await page.locator('#seeds-count').fill('1');
    await page.locator('#seeds-count').press('Tab');
    await openPanel(page, 'seeds-code');
    assert.match(await page.locator('#seeds-code .code-values').innerText(), /Train the seeds/);
    const code = await page.locator('#seeds-code pre.code').innerText();
    assert.match(code, /same recipe in law, not in bits/);
    assert.match(code, /def train\(seed, log\):/, 'the one-run script\'s train() is taken in');
    assert.equal(code.match(/ {8}EPISODES=30,/g).length, 2, 'both recipes run the learner\'s episodes');
    await page.getByRole('button', { name: 'Train 1 seed of each recipe', exact: true }).click();
    await page.waitForSelector('.dqn-seeds[data-phase="done"]', { timeout: 120_000 });
    assert.match(await page.locator('#seeds-code .code-line.active').innerText(), /after = train\(seed, log=/);
    // The seed lit is one the page has finished, with the page's verdict.
    const values = await page.locator('#seeds-code .code-values').innerText();
    const [, recipe, after] = values.match(/name = "(lesson|improved)", seed = 4, after = (None|\d+)/) ?? [];
    assert.ok(recipe, values);
    const results = await page.locator('.dqn-seeds').getAttribute('data-results');
    assert.match(results, new RegExp(`${recipe}:4:${after === 'None' ? 'none' : after}:`), results);
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.locator('#seeds-code').getByRole('button', { name: 'Download as Python' }).click(),
    ]);
    assert.equal(download.suggestedFilename(), 'icepole-dqn-seeds-4.py');
    const script = (await readFile(await download.path())).toString();
    assert.match(script, /^SEEDS = range\(4, 5\)$/m);
    assert.doesNotMatch(script, /# @|\{\{/, 'the template markers are gone');
    assert.deepEqual(await seriousAxeViolations(page), []);
  });
});

test('CartPole: a push lights env.step with what it returned, and the table\'s size follows the slider', async (t) => {
  await withApp(t, '?lesson=cartpole&seed=2', async ({ page }) => {
    await waitForApp(page);
    await openPanel(page, 'pushes-code');
    assert.match(await page.locator('#pushes-code .code-line.active').innerText(), /env\.reset\(seed=SEED\)/);
    await page.getByRole('button', { name: 'Push right →' }).click();
    await page.getByRole('button', { name: '← Push left' }).click();
    assert.match(await page.locator('#pushes-code .code-line.active').innerText(), /env\.step\(action\)/);
    const values = await page.locator('#pushes-code .code-values').innerText();
    assert.match(values, /action = 0, obs = \[-?\d\.\d{3}, -?\d\.\d{3}, -?\d\.\d{3}, -?\d\.\d{3}\], reward = 1\.0, terminated = False, truncated = False/);
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.locator('#pushes-code').getByRole('button', { name: 'Download as Python' }).click(),
    ]);
    assert.equal(download.suggestedFilename(), 'icepole-cartpole-seed-2-episode-0.py');
    const script = (await readFile(await download.path())).toString();
    assert.match(script, /^SEED = 2\nEPISODE = 0\nPUSHES = \[1, 0\]/m);
    assert.doesNotMatch(script, /# @|\{\{/, 'the template markers are gone');

    await page.locator('#field-bins').fill('12');
    await openPanel(page, 'table-code');
    assert.match(await page.locator('#table-code .code-line.active').innerText(), /^print\(/);
    assert.match(await page.locator('#table-code .code-values').innerText(), /rows = 20736, q_table\.size = 41472, weights = 1418/);
    assert.match(await page.locator('#table-size').innerText(), /20,736 table rows, 41,472 Q-values/);
    assert.match(await page.locator('#table-code pre.code').innerText(), /^BINS = 12$/m);
    const [table] = await Promise.all([
      page.waitForEvent('download'),
      page.locator('#table-code').getByRole('button', { name: 'Download as Python' }).click(),
    ]);
    assert.equal(table.suggestedFilename(), 'icepole-cartpole-table-12-bins.py');
    assert.deepEqual(await seriousAxeViolations(page), []);
  });
});
