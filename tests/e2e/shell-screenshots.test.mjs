// The README's screenshots: each part-1 lesson in a state worth showing, saved under
// docs/screenshots/ (light theme at a laptop's width, plus one phone and one dark view).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdir } from 'node:fs/promises';
import path from 'node:path';
import { withApp, waitForApp, appBaseUrl, browser, repoRoot } from '../harness.mjs';

await appBaseUrl();
await browser();

const out = path.join(repoRoot, 'docs', 'screenshots');
await mkdir(out, { recursive: true });
const shoot = (page, name) => page.screenshot({ path: path.join(out, `${name}.png`), fullPage: false });

test('screenshot: the MDP lesson mid-walk with value iteration shown', async (t) => {
  await withApp(t, '?lesson=mdp&seed=12&gamma=0.9', async ({ page }) => {
    await waitForApp(page);
    for (let i = 0; i < 6; i += 1) await page.getByRole('button', { name: 'Step', exact: true }).click();
    await page.getByLabel("Show value iteration's values and greedy policy").check();
    await page.locator('.mdp-widget').evaluate((e) => e.scrollIntoView({ block: 'start' }));
    await page.waitForTimeout(600);
    await shoot(page, 'mdp');
  });
});

test('screenshot: FrozenLake after a slip', async (t) => {
  await withApp(t, '?lesson=frozenlake&seed=4&slippery=1', async ({ page }) => {
    await waitForApp(page);
    await page.locator('#lake-canvas').focus();
    for (let i = 0; i < 40; i += 1) {
      await page.keyboard.press('ArrowRight');
      if (/but the ice slid it/.test(await page.locator('#lake-status').innerText())) break;
    }
    await page.getByLabel('Show the text render').check();
    await page.locator('.lake-widget').evaluate((e) => e.scrollIntoView({ block: 'start' }));
    await shoot(page, 'frozenlake');
  });
});

test('screenshot: Q-learning trained on the slippery lake', async (t) => {
  await withApp(t, '?lesson=qlearning&seed=7&slippery=1', async ({ page }) => {
    await waitForApp(page);
    await page.getByRole('button', { name: 'Reset' }).click();
    await page.getByRole('button', { name: /^Fast/ }).click();
    await page.waitForFunction(() => /2000 of 2000/.test(document.getElementById('q-summary').textContent));
    await page.locator('.q-widget').evaluate((e) => e.scrollIntoView({ block: 'start' }));
    await shoot(page, 'qlearning');
    await page.locator('.charts').evaluate((e) => e.scrollIntoView({ block: 'start' }));
    await shoot(page, 'qlearning-charts');
  });
});

test('screenshot: a phone in the dark theme', async (t) => {
  await withApp(t, '?lesson=frozenlake&seed=4&slippery=0', async ({ page }) => {
    await waitForApp(page);
    await shoot(page, 'phone-dark');
    assert.ok(true);
  }, { viewport: { width: 360, height: 740 }, colorScheme: 'dark' });
});
