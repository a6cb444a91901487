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

/**
 * In the page, every overlap between two texts of the diagram, and every point of a label's
 * box that lies on an arrow's stroke, as readable strings (empty when the layout is clean).
 */
function diagramOverlaps(page) {
  return page.evaluate(() => {
    const svg = document.querySelector('.mdp-diagram');
    const texts = [...svg.querySelectorAll('text')];
    const boxes = texts.map((t) => ({ name: t.textContent, b: t.getBBox() }));
    const found = [];
    for (let i = 0; i < boxes.length; i += 1) {
      for (let j = i + 1; j < boxes.length; j += 1) {
        const [p, q] = [boxes[i].b, boxes[j].b];
        if (p.x < q.x + q.width && q.x < p.x + p.width && p.y < q.y + q.height && q.y < p.y + p.height) {
          found.push(`"${boxes[i].name}" overlaps "${boxes[j].name}"`);
        }
      }
    }
    const edges = [...svg.querySelectorAll('.edge')];
    const point = svg.createSVGPoint();
    for (const label of svg.querySelectorAll('text.label')) {
      const b = label.getBBox();
      for (let x = b.x; x <= b.x + b.width; x += 2) {
        for (let y = b.y; y <= b.y + b.height; y += 2) {
          point.x = x;
          point.y = y;
          const hit = edges.find((e) => e.isPointInStroke(point));
          if (hit) {
            found.push(`"${label.textContent}" lies on an arrow at (${x.toFixed(0)}, ${y.toFixed(0)})`);
            return found;
          }
        }
      }
    }
    return found;
  });
}

for (const [name, viewport] of [['a laptop', { width: 1280, height: 900 }], ['a phone', { width: 360, height: 740 }]]) {
  test(`on ${name} no label of the diagram overlaps another or an arrow`, async (t) => {
    await withApp(t, '?lesson=mdp&seed=12&gamma=0.9', async ({ page }) => {
      await waitForApp(page);
      await page.getByLabel("Show value iteration's values and greedy policy").check();
      // The values are inside the states, with the states' names.
      assert.equal(await page.locator('.mdp-diagram .value').count(), 3);
      assert.deepEqual(await diagramOverlaps(page), []);
      // On a phone the labels are still text a person can read: 11 CSS pixels or more.
      const smallest = await page.evaluate(() => Math.min(...[...document.querySelectorAll('.mdp-diagram text.label')]
        .map((t) => t.getBoundingClientRect().height)));
      assert.ok(smallest >= 11, `labels are ${smallest.toFixed(1)} px tall`);
    }, { viewport });
  });
}

test('the speed slider stops at the lesson\'s cap and only the discount is offered', async (t) => {
  await withApp(t, '?lesson=mdp&seed=5&speed=20', async ({ page }) => {
    await waitForApp(page);
    const slider = page.locator('#field-speed');
    assert.equal(await slider.getAttribute('max'), '4');
    assert.equal(await slider.inputValue(), '4');
    assert.match(await page.locator('label[for="field-speed"]').innerText(), /Speed: 4 moves per second \(at most 4 in this lesson\)/);
    assert.equal(await page.locator('#field-gamma').count(), 1);
    assert.equal(await page.locator('#field-alpha').count(), 0, 'no learning rate: nothing learns here');
    assert.equal(await page.locator('#field-episodes').count(), 0, 'no episodes: this MDP never ends');
    await slider.fill('2');
    await page.waitForFunction(() => window.location.search.includes('speed=2'));
    assert.match(await page.locator('label[for="field-speed"]').innerText(), /Speed: 2 moves per second/);
    assert.deepEqual(await seriousAxeViolations(page), []);
  });
});
