// The shell: the app loads from a sub-path and shows its title and the list of lessons.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { withApp, waitForApp } from '../harness.mjs';

const lessonNames = ['MDP', 'FrozenLake', 'Planning', 'Q-learning', 'CliffWalking', 'CartPole', 'DQN'];

test('the app loads and shows its title and the list of lessons', async (t) => {
  await withApp(t, '', async ({ page }) => {
    await waitForApp(page);
    assert.match(await page.locator('h1').innerText(), /icepole/i);
    const nav = page.getByRole('navigation', { name: /lessons/i });
    const items = await nav.getByRole('link').allInnerTexts();
    for (const name of lessonNames) {
      assert.ok(items.some((text) => text.includes(name)), `lesson list lacks ${name}: ${items}`);
    }
  });
});
