// "Download as Python", taken from the page and run on Gymnasium and NumPy, prints what the page
// showed for the same settings: the random agents' episodes step for step, Q-learning's returns
// and Rewards line on the lesson's maps and a map of the learner's, firm or slippery, CartPole's
// random episodes, and the planner's sweeps and values. scripts/check-python-exports.sh runs
// many more settings, writing the scripts itself; here they are the page's own downloads. The
// virtual environment is the one that script makes (.venv-ref).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { withApp, waitForApp, appBaseUrl, browser, repoRoot } from '../harness.mjs';

await appBaseUrl();
await browser();

const python = path.join(repoRoot, '.venv-ref', 'bin', 'python');
const noPython = !existsSync(python) && 'no .venv-ref: run scripts/check-python-exports.sh once';

/** The script the panel `panelId` offers for download, run; resolves to its printed lines. */
async function runDownload(page, panelId) {
  const panel = page.locator(`#${panelId}`);
  if (!(await panel.evaluate((details) => details.open))) await panel.locator('summary').click();
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    page.locator(`#${panelId}`).getByRole('button', { name: 'Download as Python' }).click(),
  ]);
  const file = await download.path();
  return execFileSync(python, [file], { encoding: 'utf8', timeout: 120_000, stdio: ['ignore', 'pipe', 'ignore'] })
    .split('\n');
}

/** The line of `lines` that starts with `prefix`. */
function printed(lines, prefix) {
  const line = lines.find((l) => l.startsWith(prefix));
  assert.ok(line, `the script printed no "${prefix}" line`);
  return line;
}

const clickButton = (page, name) => page.evaluate(
  (name) => [...document.querySelectorAll('#lesson button')].find((b) => b.textContent.trim() === name).click(), name,
);

test('Q-learning: the download prints the page\'s returns and Rewards line, on any map, firm or slippery', { skip: noPython }, async (t) => {
  const cases = [
    'seed=11&map=4x4&slippery=1&episodes=500',
    'seed=12&map=8x8&slippery=0&alpha=0.5&episodes=400',
    'seed=13&map=SFFH,FFFF,HFFF,FFFG&slippery=1&gamma=0.9&episodes=300',
  ];
  for (const settings of cases) {
    await withApp(t, `?lesson=qlearning&${settings}`, async ({ page }) => {
      await waitForApp(page);
      const episodes = new URLSearchParams(settings).get('episodes');
      await clickButton(page, 'Fast');
      await page.waitForFunction((n) => document.getElementById('q-summary').textContent.includes(`${n} of ${n} episodes`), episodes, { timeout: 30_000 });
      const rewardsLine = await page.locator('#q-rewards-line').innerText();
      const [csv] = await Promise.all([
        page.waitForEvent('download'),
        page.getByRole('button', { name: 'Export returns (CSV)' }).click(),
      ]);
      const pageReturns = (await readFile(await csv.path(), 'utf8')).trim().split('\n').slice(1)
        .map((row) => Number(row.split(',')[1]));
      const lines = await runDownload(page, 'q-code');
      assert.equal(printed(lines, 'Rewards: '), rewardsLine, settings);
      const returns = JSON.parse(printed(lines, 'Returns: ').slice('Returns: '.length));
      assert.equal(returns.length, Number(episodes));
      assert.deepEqual(returns, pageReturns, `${settings}: the returns, episode by episode`);
    });
  }
});

test('FrozenLake: the download replays the page\'s random steps, slippery or firm', { skip: noPython }, async (t) => {
  for (const settings of ['seed=3&slippery=1', 'seed=21&slippery=0&map=8x8']) {
    await withApp(t, `?lesson=frozenlake&${settings}`, async ({ page }) => {
      await waitForApp(page);
      // Each Step is one call, a step or (after an episode's end) a reset; the page's log
      // keeps the newest few, so its last step is read after every click.
      const step = page.getByRole('button', { name: 'Step', exact: true });
      const pageSteps = [];
      for (let i = 0; i < 16; i += 1) {
        const before = await page.locator('.gym-log').innerText();
        await step.click();
        await page.waitForFunction((b) => document.querySelector('.gym-log').innerText !== b, before);
        const log = await page.locator('.gym-log').innerText();
        const last = [...log.matchAll(/>>> env\.(step\((\d)\)|reset\(.*\))[^\n]*\n\(([^\n]*)\)/g)].at(-1);
        const result = last[3].match(/^(\d+), ([01]), (True|False), (True|False)/);
        if (last[2] !== undefined) pageSteps.push(`${last[2]} ${result[1]} ${result[2]} ${result[3]}`);
      }
      assert.ok(pageSteps.length >= 10, `the page logged its steps: ${pageSteps}`);
      const lines = await runDownload(page, 'lake-code');
      const scriptSteps = lines
        .map((l) => l.match(/^episode \d+: action (\d) -> obs (\d+), reward ([\d.]+), terminated (True|False)/))
        .filter(Boolean)
        .map((m) => `${m[1]} ${m[2]} ${Number(m[3])} ${m[4]}`);
      assert.deepEqual(scriptSteps.slice(0, pageSteps.length), pageSteps, settings);
    });
  }
});

test('CartPole and Planning: the downloads print the page\'s episodes and sweeps', { skip: noPython }, async (t) => {
  await withApp(t, '?lesson=cartpole&seed=2', async ({ page }) => {
    await waitForApp(page);
    await clickButton(page, 'Run 100 episodes');
    const summary = await page.locator('.cart-pole-summary').innerText();
    const mean = summary.match(/Mean length: ([\d.]+) steps/)[1];
    const lengths = JSON.parse(printed(await runDownload(page, 'cartpole-code'), 'Episode lengths: ').slice('Episode lengths: '.length));
    assert.equal(lengths.length, 100);
    assert.equal((lengths.reduce((a, b) => a + b, 0) / 100).toFixed(1), mean, summary);
  });
  await withApp(t, '?lesson=planning&seed=2', async ({ page }) => {
    await waitForApp(page);
    await clickButton(page, 'Run to the end');
    await page.waitForFunction(() => /Converged after \d+ sweeps/.test(document.getElementById('plan-status').textContent));
    const status = await page.locator('#plan-status').innerText();
    const [, sweeps, start] = status.match(/Converged after (\d+) sweeps.*V\(the start\) = (\d+\.\d+)/);
    const lines = await runDownload(page, 'plan-code');
    printed(lines, `converged after ${sweeps} sweeps`);
    const values = JSON.parse(printed(lines, 'V: ').slice('V: '.length));
    assert.equal(values[0].toFixed(4), start, status);
  });
});
