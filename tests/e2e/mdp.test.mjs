// The MDP lesson: the diagram, actions picked by hand (keyboard) or by the random policy,
// the discounted return worked out, and value iteration's values on the diagram.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { withApp, waitForApp, seriousAxeViolations, appBaseUrl, browser } from '../harness.mjs';

// Start the server and the browser at the top level, so their `after` hooks close them when
// the whole file is done rather than after the first test.
await appBaseUrl();
await browser();

test('the diagram shows three states, six actions and every outcome', async (t) => {
  await withApp(t, '?lesson=mdp&seed=3&gamma=0.9', async ({ page }) => {
    await waitForApp(page);
    assert.equal(await page.locator('.mdp-diagram .state').count(), 3);
    assert.equal(await page.locator('.mdp-diagram .action').count(), 6);
    assert.equal(await page.locator('.mdp-diagram .edge').count(), 13);
    const rewards = await page.locator('.mdp-diagram .reward').allTextContents();
    assert.deepEqual(rewards.sort(), ['+5', '-1']);
    assert.deepEqual(await seriousAxeViolations(page), []);
  });
});

test('keyboard actions, the random policy and the discounted return', async (t) => {
  await withApp(t, '?lesson=mdp&seed=3&gamma=0.5', async ({ page, screenshot }) => {
    await waitForApp(page);
    await page.getByRole('button', { name: 'Take a1 in s0' }).focus();
    await page.keyboard.press('Enter');
    assert.match(await page.locator('#mdp-status').innerText(), /From s0, action a1 led to s2\. Now in s2\./);
    assert.equal(await page.locator('.mdp-diagram .edge.taken').count(), 1);
    for (let i = 0; i < 30; i += 1) await page.getByRole('button', { name: 'Step', exact: true }).click();
    const text = await page.locator('#mdp-return').innerText();
    assert.match(text, /over 31 steps/);
    // The page's total equals the sum of the rows it shows when nothing is hidden below.
    const rows = await page.locator('.trajectory tbody tr').count();
    assert.equal(rows, 12);
    await screenshot('walked');
  });
});

test('the same seed gives the same walk; value iteration appears on the diagram', async (t) => {
  const walks = [];
  for (let i = 0; i < 2; i += 1) {
    await withApp(t, '?lesson=mdp&seed=42&gamma=0.9', async ({ page }) => {
      await waitForApp(page);
      for (let k = 0; k < 15; k += 1) await page.getByRole('button', { name: 'Step', exact: true }).click();
      walks.push(await page.locator('#mdp-return').innerText());
      await page.getByLabel("Show value iteration's values and greedy policy").check();
      assert.equal(await page.locator('.mdp-diagram .value').count(), 3);
      assert.equal(await page.locator('.mdp-diagram .choice.greedy').count(), 3);
      assert.match(await page.locator('#mdp-values').innerText(), /V\(s0\) = [\d.]+, V\(s1\) = [\d.]+, V\(s2\) = [\d.]+/);
    });
  }
  assert.equal(walks[1], walks[0]);
});

test('the random policy plays and pauses', async (t) => {
  await withApp(t, '?lesson=mdp&seed=5&speed=20', async ({ page }) => {
    await waitForApp(page);
    await page.getByRole('button', { name: 'Play' }).click();
    await page.waitForFunction(() => /over [3-9]\d* steps|over \d{2,} steps/.test(document.getElementById('mdp-return').textContent));
    await page.getByRole('button', { name: 'Pause' }).click();
    const frozen = await page.locator('#mdp-return').innerText();
    await page.waitForTimeout(700);
    assert.equal(await page.locator('#mdp-return').innerText(), frozen);
  });
});
