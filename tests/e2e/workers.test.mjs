// Training in Web Workers: the worker's code loads on first use; the seeds of each DQN recipe
// give, seed for seed, what `icepole cartpole dqn --recipe R --seed S --runs N --json` prints
// (the command line runs in this test, before the page does); pause, resume and cancel leave
// nothing running; a seed whose settings the core rejects is reported and the others go on;
// and without workers (workers=0) the page trains on its main thread, says so, and gives the
// same run. How fast all this is (ten seeds of each recipe, seeds 500-509, the main thread's
// run) is measured by the browser benchmarks, bench/workers.bench.mjs.
// The live workers are counted by the page's root element's data-training-workers attribute.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { withApp, waitForApp, appBaseUrl, browser, speedTarget, seriousAxeViolations, timingTest, liveWorkers } from '../harness.mjs';
import { cliRuns, pageRuns, openDqn, setSeedCount, trainSeeds } from '../dqn-runs.mjs';

await appBaseUrl();
await browser();

/** A request for the worker's script, which carries the page's build (`?build=`). */
const isWorkerScript = (url) => new URL(url).pathname.endsWith('/worker-start.js');
const phase = (page) => page.locator('.dqn-seeds').getAttribute('data-phase');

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

timingTest('the seeds of each recipe give the command line\'s results, and the tally says how many solved', async (t) => {
  // Seeds 0 and 1: the lesson's recipe solves the first and not the second, so the tally and
  // the small multiples show both endings. (The benchmark trains the default ten.)
  const seed = 0;
  const count = 2;
  const expected = new Map([...cliRuns('lesson', seed, count), ...cliRuns('improved', seed, count)]);
  assert.equal(expected.size, 2 * count);
  await withApp(t, `?lesson=dqn&seed=${seed}`, async ({ page, screenshot }) => {
    await openDqn(page);
    await setSeedCount(page, count);
    const run = await trainSeeds(page, 180_000);
    t.diagnostic(`done=${run.finished} wall=${(run.wallMs / 1000).toFixed(1)} s fps=${run.fps.toFixed(1)} worst gap=${run.worstGapMs.toFixed(0)} ms`);
    assert.ok(run.finished, 'every seed finished');
    speedTarget(t, `${count} seeds of each DQN recipe in workers, frame rate`, run.fps, { target: 55, sanity: 20, unit: 'fps', higherIsBetter: true });
    const got = await pageRuns(page);
    assert.deepEqual(got, expected, 'each seed as the command line trains it');
    // The tally in words, from the same numbers.
    const solved = (recipe) => [...expected].filter(([k, v]) => k.startsWith(`${recipe}:`) && !v.startsWith('none')).length;
    const status = await page.locator('#seeds-status').innerText();
    assert.match(status, new RegExp(`The lesson's recipe solved ${solved('lesson')} of ${count} seeds`));
    assert.match(status, new RegExp(`the improved recipe solved ${solved('improved')} of ${count} seeds`));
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
    await setSeedCount(page, 3);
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
    assert.match(cancelled, /Seed 2[0-2]: cancelled/, 'a seed not over says it was cancelled');
    assert.doesNotMatch(cancelled, /waiting|Seed \d+: episode/, cancelled);
    assert.match(await page.locator('#seeds-status').innerText(), /before Cancel/);
    await page.waitForTimeout(1500);
    assert.equal(await label(), cancelled, 'no progress after cancel');
    // The lesson's own run: leaving the lesson terminates its worker.
    await page.getByRole('button', { name: 'Train', exact: true }).click();
    await page.waitForFunction(() => Number(document.documentElement.dataset.trainingWorkers) === 1);
    await page.getByRole('navigation', { name: 'Lessons' }).getByRole('link', { name: /CartPole/ }).click();
    await page.waitForFunction(() => Number(document.documentElement.dataset.trainingWorkers) === 0);
  });
});

test('a button that disables itself hands the keyboard to its neighbour, and only then', async (t) => {
  // A disabled button drops the focus to the page's body, and a screen reader with it.
  await withApp(t, '?lesson=dqn&seed=20', async ({ page }) => {
    await openDqn(page);
    await setSeedCount(page, 2);
    const focused = () => page.evaluate(() => document.activeElement?.textContent ?? null);
    await page.getByRole('button', { name: 'Train 2 seeds of each recipe', exact: true }).focus();
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => document.querySelector('.dqn-seeds').dataset.phase === 'running');
    await page.waitForFunction(() => document.activeElement?.textContent === 'Pause');
    await page.keyboard.press('Enter');
    assert.equal(await focused(), 'Resume', 'Pause stays enabled, so it keeps the focus');
    await page.keyboard.press('Tab');
    assert.equal(await focused(), 'Cancel');
    await page.keyboard.press('Enter');
    assert.equal(await phase(page), 'cancelled');
    await page.waitForFunction(() => document.activeElement?.textContent === 'Train 2 seeds of each recipe');
    // Focus the learner moved away (a click on the lesson's text) is not pulled back.
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => document.activeElement?.textContent === 'Pause');
    await page.locator('.dqn-seeds h3').first().click();
    const holder = () => page.evaluate(() => document.activeElement?.id || document.activeElement?.tagName);
    const clicked = await holder(); // the lesson's <main>, focusable by script, or the body
    assert.notEqual(clicked, 'BUTTON');
    await page.evaluate(() => [...document.querySelectorAll('.dqn-seeds button')].find((b) => b.textContent === 'Cancel').click());
    assert.equal(await phase(page), 'cancelled');
    await page.waitForTimeout(200);
    assert.equal(await holder(), clicked, 'the focus stays where the click put it');
  });
});

test('P trains, pauses and resumes the seeds from within their panel, and the lesson\'s run elsewhere', async (t) => {
  await withApp(t, '?lesson=dqn&seed=20', async ({ page }) => {
    await openDqn(page);
    await setSeedCount(page, 2);
    const lessonToggle = page.locator('.dqn-lesson .controls [data-shortcut="toggle"]');
    await page.getByRole('button', { name: 'Train 2 seeds of each recipe', exact: true }).focus();
    await page.keyboard.press('p');
    await page.waitForFunction(() => document.querySelector('.dqn-seeds').dataset.phase === 'running');
    assert.equal(await lessonToggle.innerText(), 'Train', 'the lesson\'s own run has not started');
    // The focus keeper hands the focus to Pause, still in the panel: P pauses, then resumes.
    await page.waitForFunction(() => document.activeElement?.textContent === 'Pause');
    await page.keyboard.press('p');
    assert.equal(await phase(page), 'paused');
    await page.keyboard.press('p');
    assert.equal(await phase(page), 'running');
    // From the seeds' code panel, inside theirs, too.
    await page.locator('.dqn-seeds summary').first().focus();
    await page.keyboard.press('p');
    assert.equal(await phase(page), 'paused');
    assert.equal(await lessonToggle.innerText(), 'Train');
    // Outside the panel P is the lesson's own Train, and leaves the seeds as they are.
    await lessonToggle.focus();
    await page.keyboard.press('p');
    await page.waitForFunction(() => document.querySelector('.dqn-lesson .controls [data-shortcut="toggle"]').textContent === 'Pause training');
    assert.equal(await phase(page), 'paused');
    await page.waitForFunction(() => /Episodes: [1-9]/.test(document.querySelector('.dqn-lesson .progress-label').textContent));
    await page.keyboard.press('p');
    await page.waitForFunction(() => document.querySelector('.dqn-lesson .controls [data-shortcut="toggle"]').textContent === 'Resume training');
    // The panel has no Reset of its own: R there resets the lesson's run, as anywhere.
    await page.locator('.dqn-seeds summary').first().focus();
    await page.keyboard.press('r');
    await page.waitForFunction(() => document.querySelector('.dqn-lesson .controls [data-shortcut="toggle"]').textContent === 'Train');
    assert.equal(await phase(page), 'paused');
    await page.getByRole('button', { name: 'Cancel' }).click();
    assert.equal(await phase(page), 'cancelled');
  });
});

test('a button with nothing enabled beside it parks the focus on its section, then has it back', async (t) => {
  // Every widget's button that disables itself has Pause or Cancel beside it today; the focus
  // keeper must still neither drop the focus to the body nor jump to a control further down
  // the lesson where nothing near is enabled. A section of that kind, put into the lesson:
  await withApp(t, '?lesson=qlearning&seed=3', async ({ page }) => {
    await waitForApp(page);
    await page.evaluate(() => {
      const section = document.createElement('section');
      section.className = 'widget probe';
      section.innerHTML = '<div><input aria-label="Count"><button type="button">Run it</button></div>';
      document.querySelector('#lesson section').after(section);
      const [field, button] = section.querySelectorAll('input, button');
      button.onclick = () => {
        field.disabled = button.disabled = true;
        setTimeout(() => { field.disabled = button.disabled = false; }, 300);
      };
      button.focus();
      // Where the focus is at each frame, from before the key press until it is back.
      const where = (window.focusSeen = []);
      const look = () => {
        const a = document.activeElement;
        const name = a === document.body ? 'body' : a.matches('section') ? `section.${a.className.split(' ').pop()}` : a.textContent;
        if (where.at(-1) !== name) where.push(name);
        if (!(name === 'Run it' && where.length > 1)) requestAnimationFrame(look);
      };
      look();
    });
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => window.focusSeen.length > 1 && window.focusSeen.at(-1) === 'Run it', null, { timeout: 10_000 });
    const where = await page.evaluate(() => window.focusSeen);
    assert.deepEqual(where, ['Run it', 'section.probe', 'Run it'], where.join(' > '));
  });
});

test('the Q-learning comparison pauses, resumes and cancels, keeps what finished, and leaves nothing running', async (t) => {
  // 20 seeds a side on the 8x8 lake, 20,000 episodes each: a few seconds of work, time to
  // pause and cancel it half-way.
  await withApp(t, '?lesson=qlearning&seed=3&map=8x8&episodes=20000', async ({ page }) => {
    await waitForApp(page);
    const compare = page.locator('.compare');
    const phase = () => compare.getAttribute('data-phase');
    const progress = () => page.evaluate(() => Number(document.getElementById('compare-progress').value));
    await page.getByLabel('Seeds per side').fill('20');
    await page.getByLabel('Seeds per side').press('Tab');
    await compare.getByRole('button', { name: 'Compare 20 seeds of each' }).focus();
    await page.keyboard.press('Enter');
    assert.equal(await phase(), 'running');
    // Compare disables itself: the keyboard is handed to Pause, beside it.
    await page.waitForFunction(() => document.activeElement?.textContent === 'Pause');
    await page.waitForFunction(() => Number(document.getElementById('compare-progress').value) > 0.05, null, { timeout: 30_000 });
    assert.ok(await liveWorkers(page) >= 1);
    // P, from within the panel, pauses it.
    await page.keyboard.press('p');
    assert.equal(await phase(), 'paused');
    assert.match(await page.locator('#compare-status').innerText(), /^Paused after \d+ of 40 runs/);
    await page.waitForTimeout(400); // the answers to the pause arrive
    const paused = await progress();
    await page.waitForTimeout(1500);
    assert.equal(await progress(), paused, 'nothing trains while paused');
    await compare.getByRole('button', { name: 'Resume' }).click();
    assert.equal(await phase(), 'running');
    await page.waitForFunction((before) => Number(document.getElementById('compare-progress').value) > before, paused, { timeout: 30_000 });
    // Cancel once some runs have finished, and before all have.
    await page.waitForFunction(() => /Comparing: [1-9]\d* of 40 runs done/.test(document.getElementById('compare-status').textContent), null, { timeout: 30_000 });
    // A pause that crossed a run's last report on its way did not make a run of it fail.
    assert.equal(await compare.locator('.error').count(), 0, await compare.innerText());
    await compare.getByRole('button', { name: 'Cancel' }).click();
    assert.equal(await phase(), 'cancelled');
    assert.equal(await liveWorkers(page), 0, 'cancel terminates every worker');
    const status = await page.locator('#compare-status').innerText();
    const [, finished] = status.match(/^Cancelled: (\d+) of 40 runs had finished, and the charts show those\.$/) ?? [];
    assert.ok(Number(finished) >= 1 && Number(finished) < 40, status);
    // The charts' captions count the runs that finished, each side its own.
    const sides = (await compare.locator('.side-by-side').innerText()).match(/(\d+) runs?, on average/g) ?? [];
    const shown = sides.map((x) => Number(x.match(/\d+/)[0])).reduce((a, b) => a + b, 0);
    assert.equal(shown, Number(finished), sides.join(', '));
    const after = await progress();
    await page.waitForTimeout(1500);
    assert.equal(await progress(), after, 'no progress after cancel');
    // And it starts again from the start.
    await compare.getByRole('button', { name: 'Compare 20 seeds of each' }).click();
    assert.equal(await phase(), 'running');
    await compare.getByRole('button', { name: 'Cancel' }).click();
    assert.equal(await liveWorkers(page), 0);
  });
});

test('a seed whose settings the core rejects is reported, and the others go on', async (t) => {
  // A replay memory of 10 is too small for the improved recipe's 1,000-step warm-up, not for
  // the lesson's recipe.
  await withApp(t, '?lesson=dqn&seed=0&memory=10', async ({ page }) => {
    await openDqn(page);
    await setSeedCount(page, 2);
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
  // The lesson's recipe, which trains fast: seed 0 solves after the command line's trials.
  const after = cliRuns('lesson', 0, 1).get('lesson:0').split(':')[0];
  await withApp(t, '?lesson=dqn&seed=0&draw_every=10&workers=0', async ({ page }) => {
    const requested = [];
    page.on('request', (r) => requested.push(r.url()));
    await openDqn(page);
    assert.match(await page.locator('#dqn-backend').innerText(), /on the page's main thread.*workers=0/);
    await page.getByRole('button', { name: 'Train', exact: true }).click();
    await page.waitForFunction(() => /Solved after \d+ trials/.test(document.querySelector('.dqn-log').textContent), null, { timeout: 120_000 });
    assert.match(await page.locator('.dqn-log').innerText(), new RegExp(`Solved after ${after} trials`));
    assert.equal(await liveWorkers(page), 0, 'no worker started');
    assert.ok(!requested.some(isWorkerScript), 'no worker script requested');
  });
});
