// FrozenLake: the grid drawn on a canvas, played with the arrow keys, slips shown, a random
// agent, maps (named, random, typed with the core's messages) and the text render.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { withApp, waitForApp, seriousAxeViolations, appBaseUrl, browser } from '../harness.mjs';

// Start the server and the browser at the top level, so their `after` hooks close them when
// the whole file is done rather than after the first test.
await appBaseUrl();
await browser();

/** RGB of the canvas pixel at the centre of `state`'s cell (the grid fills the square canvas). */
async function cellPixel(page, state, cols, dx = 0, dy = 0) {
  return page.evaluate(([state, cols, dx, dy]) => {
    const c = document.getElementById('lake-canvas');
    const size = Math.floor(c.width / cols);
    const x = Math.floor((state % cols + 0.5) * size + dx * size);
    const y = Math.floor((Math.floor(state / cols) + 0.5) * size + dy * size);
    return Array.from(c.getContext('2d').getImageData(x, y, 1, 1).data.slice(0, 3));
  }, [state, cols, dx, dy]);
}

const HOLE = [0x0b, 0x2a, 0x4a];
const GOAL = [0xf2, 0xb1, 0x1b];
const AGENT = [0xd6, 0x28, 0x28];

test('the lake is drawn and the arrow keys walk the agent to the goal', async (t) => {
  await withApp(t, '?lesson=frozenlake&seed=1&slippery=0', async ({ page, screenshot }) => {
    await waitForApp(page);
    assert.deepEqual(await cellPixel(page, 5, 4), HOLE, 'state 5 is a hole');
    assert.deepEqual(await cellPixel(page, 15, 4, 0.3, 0.3), GOAL, 'state 15 is the goal');
    assert.deepEqual(await cellPixel(page, 0, 4), AGENT, 'the agent starts on S');
    await page.locator('#lake-canvas').focus();
    for (const key of ['ArrowDown', 'ArrowDown', 'ArrowRight']) await page.keyboard.press(key);
    assert.match(await page.locator('#lake-status').innerText(), /Step 3\. Moved Right\./);
    assert.deepEqual(await cellPixel(page, 9, 4), AGENT, 'the agent is on row 3, column 2');
    await screenshot('walk');
    for (const key of ['ArrowRight', 'ArrowDown', 'ArrowRight']) await page.keyboard.press(key);
    assert.match(await page.locator('#lake-status').innerText(), /Reached the goal/);
    assert.match(await page.locator('.tally').innerText(), /Episodes finished: 1\. Reached the goal: 1\./);
    assert.deepEqual(await seriousAxeViolations(page), []);
  });
});

test('on slippery ice a slip shows the intended and the executed move', async (t) => {
  await withApp(t, '?lesson=frozenlake&seed=4&slippery=1', async ({ page }) => {
    await waitForApp(page);
    await page.locator('#lake-canvas').focus();
    let slipped = false;
    for (let i = 0; i < 40 && !slipped; i += 1) {
      await page.keyboard.press('ArrowRight');
      slipped = /but the ice slid it/.test(await page.locator('#lake-status').innerText());
    }
    assert.ok(slipped, 'forty presses without a single slip');
  });
});

test('the random agent plays, pauses, steps and resets', async (t) => {
  await withApp(t, '?lesson=frozenlake&seed=9&speed=1000', async ({ page }) => {
    await waitForApp(page);
    await page.getByRole('button', { name: 'Play' }).click();
    await page.waitForFunction(() => /Episodes finished: [1-9]/.test(document.querySelector('.tally').textContent));
    await page.getByRole('button', { name: 'Pause' }).click();
    const paused = await page.locator('.tally').innerText();
    await page.waitForTimeout(200);
    assert.equal(await page.locator('.tally').innerText(), paused, 'nothing moves while paused');
    await page.getByRole('button', { name: 'Reset' }).click();
    assert.match(await page.locator('.tally').innerText(), /Episodes finished: 0\./);
    await page.getByRole('button', { name: 'Step', exact: true }).click();
    assert.match(await page.locator('#lake-status').innerText(), /^Step 1\./);
  });
});

test('maps: 8x8, random from the seed, typed with the core\'s messages, and the text render', async (t) => {
  await withApp(t, '?lesson=frozenlake&seed=21&map=random', async ({ page }) => {
    await waitForApp(page);
    const label = await page.locator('#lake-canvas').getAttribute('aria-label');
    assert.match(label, /8 by 8/);
    await page.getByLabel('Map').selectOption('typed');
    await page.getByLabel(/^Rows/).fill('SFF FG');
    await page.getByRole('button', { name: 'Use map' }).click();
    assert.match(await page.locator('#typed-map-error').innerText(), /row 1 has 2 tiles but row 0 has 3/);
    await page.getByLabel(/^Rows/).fill('SFH FFF HFG');
    await page.getByRole('button', { name: 'Use map' }).click();
    await page.waitForFunction(() => new URL(location.href).searchParams.get('map') === 'SFH,FFF,HFG');
    await page.getByLabel('Show the text render').check();
    const pre = page.locator('.text-render');
    assert.equal((await pre.innerText()).trim().split('\n').slice(-3).join(','), 'SFH,FFF,HFG');
    assert.equal(await pre.locator('mark').innerText(), 'S');
  });
});

test('an agent that falls into a hole is drawn sinking, not standing on it', async (t) => {
  await withApp(t, '?lesson=frozenlake&seed=1&slippery=0', async ({ page }) => {
    await waitForApp(page);
    await page.locator('#lake-canvas').focus();
    for (const key of ['ArrowDown', 'ArrowRight']) await page.keyboard.press(key);
    assert.match(await page.locator('#lake-status').innerText(), /hole/i);
    // Above the water line the agent's colour, below it the hole's: half of it has sunk.
    assert.deepEqual(await cellPixel(page, 5, 4, 0, -0.08), AGENT, 'the top half shows');
    assert.deepEqual(await cellPixel(page, 5, 4, 0, 0.1), HOLE, 'the bottom half is under water');
  });
});
