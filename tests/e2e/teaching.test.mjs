// The lesson taught, not only run (issue 14): Gymnasium's interface shown for each step, the
// predictions answered by the runs (checked against the command line), the Q-table's zeros
// until the first goal, the reward-design trap, and the glossary reached from its terms.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { withApp, waitForApp, seriousAxeViolations, appBaseUrl, browser, icepoleCli } from '../harness.mjs';

await appBaseUrl();
await browser();

/** The command line's run of the lesson's Q-learning, as JSON (built by `cargo test`). */
function cliRun(seed, slippery) {
  const cli = icepoleCli();
  const args = ['frozenlake', 'qlearn', '--seed', String(seed), ...(slippery ? ['--slippery'] : [])];
  const line = execFileSync(cli, args, { encoding: 'utf8' }).trim().split('\n').at(-1);
  const json = JSON.parse(execFileSync(cli, [...args, '--json'], { encoding: 'utf8' }).trim());
  return { line, returns: json.returns };
}

test('each Reset and Step prints what Gymnasium returns, and what old gym returned', async (t) => {
  await withApp(t, '?lesson=frozenlake&seed=4&map=4x4&slippery=0', async ({ page }) => {
    await waitForApp(page);
    const log = page.locator('#gym-log');
    await assert.doesNotReject(log.waitFor());
    let text = await log.innerText();
    assert.match(text, />>> env = gym\.make\("FrozenLake-v1", desc=\["SFFF", "FHFH", "FFFH", "HFFG"\], is_slippery=False\)/);
    assert.match(text, /env\.observation_space\nDiscrete\(16\)/);
    assert.match(text, />>> env\.reset\(seed=4\)\n\(0, \{'prob': 1\}\)/);
    await page.getByRole('button', { name: 'Move right' }).click();
    await page.getByRole('button', { name: 'Move down' }).click();
    text = await log.innerText();
    assert.match(text, />>> env\.step\(2\) {2}# Right\n\(1, 0, False, False, \{'prob': 1\.0\}\)/);
    // Down from square 1 is the hole at 5: terminated, reward 0.
    assert.match(text, />>> env\.step\(1\) {2}# Down\n\(5, 0, True, False, \{'prob': 1\.0\}\)/);
    await page.getByLabel("gym 0.17 (the lesson's notebook)").check();
    text = await log.innerText();
    assert.match(text, /FrozenLake-v0/);
    assert.match(text, />>> env\.seed\(4\); env\.reset\(\)\n0\n/);
    assert.match(text, /\(5, 0\.0, True, \{'prob': 1\.0\}\)/);
    assert.deepEqual(await seriousAxeViolations(page), []);
  });
});

test('on slippery ice the step reports the drawn outcome\'s probability', async (t) => {
  await withApp(t, '?lesson=frozenlake&seed=2&map=4x4&slippery=1', async ({ page }) => {
    await waitForApp(page);
    await page.locator('#gym-log').waitFor();
    for (let i = 0; i < 3; i += 1) await page.getByRole('button', { name: 'Move right' }).click();
    const probs = [...(await page.locator('#gym-log').innerText()).matchAll(/(?:True|False), \{'prob': ([\d.]+)\}\)/g)].map((m) => m[1]);
    assert.ok(probs.length >= 1, 'no step printed');
    for (const p of probs) assert.ok(['0.3333333333333333', '0.33333333333333337', '1.0'].includes(p), p);
  });
});

test('the MDP prediction waits for a guess and the answer is value iteration\'s', async (t) => {
  await withApp(t, '?lesson=mdp&seed=0', async ({ page }) => {
    await waitForApp(page);
    const run = page.locator('#mdp-gamma-run');
    assert.ok(await run.isDisabled(), 'the run is offered before a guess');
    await page.getByLabel('Yes: a1, the gamble').check();
    await run.click();
    const answer = await page.locator('#mdp-gamma-answer').innerText();
    assert.match(answer, /You predicted “Yes: a1, the gamble”; the run says “No: a0, the safe move”\./);
    assert.match(answer, /Q\(s2, a0\) = 0\.000 and Q\(s2, a1\) = -0\.086/);
    assert.deepEqual(await seriousAxeViolations(page), []);
  });
});

test('the Q-learning predictions reveal the runs\' own Rewards lines, as the command line prints them', async (t) => {
  const seed = 7;
  await withApp(t, `?lesson=qlearning&seed=${seed}`, async ({ page }) => {
    await waitForApp(page);
    await page.locator('#lake-firm-prompt').getByRole('radio').first().check();
    await page.locator('#lake-firm-run').click();
    const firm = await page.locator('#lake-firm-answer').innerText();
    const cliFirm = cliRun(seed, false);
    assert.ok(firm.includes(cliFirm.line), `${firm}\nvs ${cliFirm.line}`);
    const counts = cliFirm.line.match(/[\d]+\./g).map(Number);
    const first = counts.findIndex((c) => c > 190);
    assert.match(firm, new RegExp(first < 0 ? 'no tenth passed 190' : `first passed 190 in tenth ${first + 1} `));

    await page.locator('#lake-slippery-prompt').getByRole('radio').nth(1).check();
    await page.locator('#lake-slippery-run').click();
    const slippery = await page.locator('#lake-slippery-answer').innerText();
    const cliSlippery = cliRun(seed, true);
    assert.ok(slippery.includes(cliSlippery.line), `${slippery}\nvs ${cliSlippery.line}`);
    const last = Number(cliSlippery.line.match(/([\d]+)\.\]$/)[1]);
    assert.ok(slippery.includes(`${last} goals in the last 200`), slippery);
    assert.deepEqual(await seriousAxeViolations(page), []);
  });
});

test('the table is said to stay at zero until the first goal, the episode named from the run', async (t) => {
  const seed = 3;
  await withApp(t, `?lesson=qlearning&seed=${seed}&map=4x4&slippery=1&alpha=0.1&gamma=0.95&episodes=2000`, async ({ page }) => {
    await waitForApp(page);
    await page.getByRole('button', { name: 'Step', exact: true }).click();
    assert.match(await page.locator('#q-table-note').innerText(), /^No goal yet, so every value in the table is still 0/);
    await page.getByRole('button', { name: /^Fast/ }).click();
    await page.waitForFunction(() => /2000 of 2000 episodes/.test(document.getElementById('q-summary').textContent), null, { timeout: 30_000 });
    const { line, returns } = cliRun(seed, true);
    const first = returns.findIndex((r) => r > 0) + 1;
    assert.match(await page.locator('#q-table-note').innerText(), new RegExp(`^Episode ${first} was the first to reach the goal`));
    assert.equal(await page.locator('#q-rewards-line').innerText(), line);
  });
});

test('paid for ice, the trained agent farms it until the time limit', async (t) => {
  await withApp(t, '?lesson=qlearning&seed=11', async ({ page }) => {
    await waitForApp(page);
    await page.getByLabel('At the goal, as before').check();
    await page.locator('#lake-bonus-run').click();
    const answer = await page.locator('#lake-bonus-answer').innerText();
    assert.match(answer, /the run says “Nowhere: it stays on the ice until the time limit”/);
    assert.match(answer, /still walking on the ice when the limit stopped it after 100 steps, collecting 10\.0/);
  });
});

test('a term in the text opens the glossary at its entry', async (t) => {
  await withApp(t, '?lesson=mdp', async ({ page }) => {
    await waitForApp(page);
    const link = page.locator('.lesson-text a.term[href="#term-policy"]');
    await link.waitFor();
    await page.locator('#glossary .glossary-list').waitFor({ state: 'attached' });
    assert.equal(await page.locator('#glossary').getAttribute('open'), null);
    await link.click();
    await page.waitForFunction(() => document.getElementById('glossary').open);
    assert.ok(await page.locator('#term-policy').isVisible());
    assert.match(await page.locator('#term-policy + dd').innerText(), /rule for acting/);
    // Every term linked from any lesson's text has its entry.
    const ids = await page.evaluate(() => [...document.querySelectorAll('#glossary dt')].map((d) => d.id));
    for (const term of ['agent', 'observation', 'state', 'return', 'discount', 'policy', 'q', 'off-policy',
      'epsilon', 'replay', 'target-network', 'terminated', 'truncated']) {
      assert.ok(ids.includes(`term-${term}`), term);
    }
    assert.deepEqual(await seriousAxeViolations(page), []);
  });
});

test('the agent\'s view shows numbers only, with the actions\' meanings shuffled by the seed', async (t) => {
  await withApp(t, '?lesson=frozenlake&seed=9&map=4x4&slippery=0', async ({ page }) => {
    await waitForApp(page);
    await page.getByLabel('See it as the agent does: numbers only').check();
    assert.equal(await page.locator('#lake-canvas').count(), 0, 'the lake is still drawn');
    assert.equal(await page.locator('#gym-log').count(), 0, 'the Gymnasium panel names the actions');
    const view = page.locator('#agent-view');
    assert.match(await view.innerText(), /Observation: 0/);
    await page.locator('.agent-key summary').click();
    const key = Object.fromEntries((await page.locator('#agent-key').innerText()).split(', ')
      .map((pair) => pair.split(' = ')).map(([k, name]) => [name, Number(k)]));
    assert.deepEqual(Object.keys(key).sort(), ['Down', 'Left', 'Right', 'Up']);
    await page.getByRole('button', { name: `Action ${key.Right}`, exact: true }).click();
    assert.match(await view.innerText(), /Observation: 1\s+Reward of the last step: 0/);
    await page.getByRole('button', { name: `Action ${key.Down}`, exact: true }).click();
    assert.match(await view.innerText(), /Observation: 5[\s\S]*terminated: true/);
    assert.doesNotMatch(await view.locator('.agent-readout').innerText(), /hole|goal/i);
    assert.deepEqual(await seriousAxeViolations(page), []);
  });
});

test('CartPole: the random agent\'s prediction is the page\'s own 100 episodes, and the table size grows with the bins', async (t) => {
  await withApp(t, '?lesson=cartpole&seed=12', async ({ page }) => {
    await waitForApp(page);
    await page.locator('#cart-random-prompt').getByRole('radio').nth(2).check();
    await page.locator('#cart-random-run').click();
    const answer = await page.locator('#cart-random-answer').innerText();
    const mean = answer.match(/lasted ([\d.]+) steps on average/)[1];
    await page.getByRole('button', { name: 'Run 100 episodes' }).click();
    await page.waitForFunction(() => /Episodes finished: 100\./.test(document.querySelector('.cart-pole-summary').textContent));
    assert.match(await page.locator('.cart-pole-summary').innerText(), new RegExp(`Mean length: ${mean.replace('.', '\\.')} steps`));

    assert.match(await page.locator('#table-size').innerText(), /10\^4 = 10,000 table rows, 20,000 Q-values/);
    await page.locator('#field-bins').fill('20');
    assert.match(await page.locator('#table-size').innerText(), /20\^4 = 160,000 table rows, 320,000 Q-values[\s\S]*1,418 weights/);
    assert.deepEqual(await seriousAxeViolations(page), []);
  });
});

test('told only its row, the same Q-learning cannot cross firm ice', async (t) => {
  const seed = 5;
  await withApp(t, `?lesson=qlearning&seed=${seed}`, async ({ page }) => {
    await waitForApp(page);
    await page.getByLabel(/^Nearly all, as with the full state/).check();
    await page.locator('#lake-row-run').click();
    const answer = await page.locator('#lake-row-answer').innerText();
    assert.match(answer, /the run says “Hardly any \(fewer than 50\)”/);
    // The full-state run it is compared with is the command line's.
    assert.ok(answer.includes(`Seeing its square: ${cliRun(seed, false).line}`), answer);
  });
});

test('FrozenLake: the random agent\'s prediction counts its own 1000 episodes, on the lake on screen', async (t) => {
  await withApp(t, '?lesson=frozenlake&seed=6&map=4x4&slippery=1', async ({ page }) => {
    await waitForApp(page);
    const prompt = page.locator('#lake-random-prompt');
    assert.match(await prompt.innerText(), /4 by 4 lake with slippery ice \(seed 6\)/);
    await prompt.getByRole('radio').first().check();
    await page.locator('#lake-random-run').click();
    const answer = await page.locator('#lake-random-answer').innerText();
    const goals = Number(answer.match(/reached the goal in (\d+) of 1000 episodes/)[1]);
    const chosen = goals < 10 ? 'Fewer than 10' : goals < 50 ? '10 to 49' : goals < 200 ? '50 to 199' : '200 or more';
    assert.ok(answer.includes(`“${chosen}”`), answer);
    // The lesson's figure for this lake: about one in seventy.
    assert.ok(goals > 5 && goals < 40, answer);
  });
});

test('the lesson\'s two runs as presets, each ending with the lesson\'s Rewards line', async (t) => {
  const seed = 8;
  await withApp(t, `?lesson=qlearning&seed=${seed}&map=8x8&alpha=0.5&episodes=300`, async ({ page }) => {
    await waitForApp(page);
    for (const [name, slippery] of [['Lesson run 1: firm ice', false], ['Lesson run 2: slippery ice', true]]) {
      await page.getByRole('button', { name }).click();
      await page.waitForFunction((s) => new URL(location.href).searchParams.get('slippery') === s, slippery ? '1' : '0');
      const url = new URL(page.url());
      assert.deepEqual([url.searchParams.get('alpha'), url.searchParams.get('episodes'), url.searchParams.get('map')], ['0.1', '2000', '4x4']);
      await page.getByRole('button', { name: /^Fast/ }).click();
      await page.waitForFunction(() => /2000 of 2000 episodes/.test(document.getElementById('q-summary').textContent), null, { timeout: 30_000 });
      assert.equal(await page.locator('#q-rewards-line').innerText(), cliRun(seed, slippery).line);
    }
  });
});

test('the Q-table as the agent holds it: numbers by observation, filled in by the same run', async (t) => {
  await withApp(t, '?lesson=qlearning&seed=3&map=4x4&slippery=0&alpha=0.1&gamma=0.95&episodes=2000', async ({ page }) => {
    await waitForApp(page);
    await page.getByLabel('See it as the agent does: numbers only').check();
    const table = page.locator('#q-agent-table');
    const cells = () => table.locator('tbody tr').evaluateAll((rows) => rows.map((r) => [...r.cells].map((c) => c.textContent)));
    let rows = await cells();
    assert.equal(rows.length, 16);
    assert.ok(rows.every((r, s) => r[0] === String(s) && r.slice(1).every((v) => v === '0.000')), JSON.stringify(rows));
    assert.match(await page.locator('#q-agent-readout').innerText(), /No step yet/);
    // The agent's view has no tiles: no lake canvas, no words for moves.
    assert.equal(await page.locator('#q-canvas').count(), 0);
    const step = page.getByRole('button', { name: /^Step/ });
    await step.click();
    const readout = await page.locator('#q-agent-readout').innerText();
    const m = readout.match(/Episode 1, step 1: in observation 0 the agent took action (\d), was paid 0 and now observes (\d+)\./);
    assert.ok(m, readout);
    assert.equal(await table.locator('tr.current th').innerText(), m[2]);
    assert.equal(await table.locator('td.updated').count(), 1);
    // The same run trained to the end: the step into the goal (from 14, action 2) is worth
    // about 1, and the terminal squares (the holes, the goal) never get a value.
    await page.getByRole('button', { name: /^Fast/ }).click();
    await page.waitForFunction(() => /2000 of 2000 episodes/.test(document.getElementById('q-summary').textContent), null, { timeout: 30_000 });
    rows = await cells();
    assert.equal(rows[14][3], '1.000', JSON.stringify(rows[14]));
    for (const terminal of [5, 7, 11, 12, 15]) assert.deepEqual(rows[terminal].slice(1), ['0.000', '0.000', '0.000', '0.000']);
    assert.ok(rows.filter((r) => r.slice(1).some((v) => v !== '0.000')).length >= 6, JSON.stringify(rows));
  });
});

test('DQN: predict how many seeds the lesson\'s recipe solves; the seeds answer', async (t) => {
  await withApp(t, '?lesson=dqn&seed=3', async ({ page }) => {
    await waitForApp(page);
    await page.locator('#seeds-count').fill('3');
    await page.locator('#seeds-count').press('Tab');
    const prompt = page.locator('#dqn-seeds-prompt');
    assert.match(await prompt.innerText(), /3 seeds \(from seed 3 on\)/);
    const run = page.getByRole('button', { name: 'Run it: train 3 seeds of each recipe' });
    assert.ok(await run.isDisabled(), 'the run waits for a prediction');
    await prompt.getByRole('radio').nth(1).check();
    await run.click();
    const answer = await page.locator('#dqn-seeds-answer').innerText({ timeout: 120_000 });
    const results = (await page.locator('.dqn-seeds').getAttribute('data-results')).trim().split(' ');
    const solved = (recipe) => results.filter((r) => r.startsWith(`${recipe}:`) && r.split(':')[2] !== 'none').length;
    assert.equal(results.length, 6);
    assert.ok(answer.includes(`The lesson's recipe solved ${solved('lesson')} of 3 seeds`), answer);
    assert.ok(answer.includes(`the improved recipe solved ${solved('improved')} of 3`), answer);
    const share = ['Fewer than a third', 'From a third to two thirds', 'From a third to two thirds', 'All of them'][solved('lesson')];
    assert.ok(answer.includes(`“${share}”`), answer);
  });
});

/** The command line's random episode on the firm 4x4 lake: its step count and how it ended. */
function cliWalk(seed) {
  const cli = icepoleCli();
  const last = execFileSync(cli, ['frozenlake', 'render', '--seed', String(seed)], { encoding: 'utf8' })
    .trim().split('\n').at(-1);
  const [, steps, ending] = last.match(/after (\d+) steps: (.*)\.$/);
  return { steps: Number(steps), ending };
}

test('labels against rewards: every square labelled for supervised learning, only zeros from a walk', async (t) => {
  await withApp(t, '?lesson=mdp&seed=3', async ({ page }) => {
    await waitForApp(page);
    const arrows = await page.locator('#labels-supervised td').allInnerTexts();
    // Sixteen squares; the four holes and the goal choose nothing, the other eleven have a move.
    assert.equal(arrows.length, 16);
    assert.equal(arrows.filter((a) => /[←↓→↑]/.test(a)).length, 11);
    await page.getByRole('button', { name: 'Walk at random' }).click();
    const summary = page.locator('#labels-summary');
    const cli = cliWalk(3);
    assert.match(await summary.innerText(), new RegExp(`^Seed 3: ${cli.steps} moves?`));
    const steps = (await page.locator('#labels-steps').innerText()).split('; ');
    assert.equal(steps.length, cli.steps);
    if (cli.ending !== 'reached the goal') assert.ok(steps.every((s) => / r=0 /.test(s)), steps.join('; '));
    // Walking until the goal: the last step alone pays 1, and the seed it names is the first
    // from the next one on whose walk the command line also sees reach the goal.
    await page.getByRole('button', { name: 'Walk until one reaches the goal' }).click();
    const text = await summary.innerText();
    const [, tries, from] = text.match(/on walk (\d+) from seed (\d+)/).map(Number);
    assert.equal(from, 4);
    const seed = from + tries - 1;
    assert.equal(cliWalk(seed).ending, 'reached the goal');
    for (let s = from; s < seed; s += 1) assert.notEqual(cliWalk(s).ending, 'reached the goal', `seed ${s}`);
    const goalSteps = (await page.locator('#labels-steps').innerText()).split('; ');
    assert.match(goalSteps.at(-1), / r=1 s'=15$/);
    assert.ok(goalSteps.slice(0, -1).every((s) => / r=0 /.test(s)));
    assert.deepEqual(await seriousAxeViolations(page), []);
  });
});
