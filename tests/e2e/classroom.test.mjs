// The classroom: one widget embedded alone, an iframe that keeps the lesson's height, presenter
// mode, the print stylesheet, and keyboard shortcuts that leave text fields alone.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { withApp, waitForApp, noticesText, appBaseUrl, browser, seriousAxeViolations } from '../harness.mjs';

await appBaseUrl();
await browser();

test('widget= embeds one widget alone; a name the lesson lacks gets a notice', async (t) => {
  await withApp(t, '?lesson=mdp&seed=3&widget=diagram', async ({ page }) => {
    await waitForApp(page);
    assert.equal(await page.locator('[data-widget="diagram"]').count(), 1);
    assert.equal(await page.locator('[data-widget="return"]').count(), 0);
    assert.equal(await page.locator('.lesson-nav, h1, .lesson-text').count(), 0);
    assert.deepEqual(await seriousAxeViolations(page), []);
  });
  // Every lesson's widget alone, without the lesson's heading and prose.
  for (const [lesson, widget, selector] of [['planning', 'planner', '#plan-status'], ['cliffwalking', 'race', '#cliff-status'],
    ['cartpole', 'cart', '.cart-pole-canvas'], ['frozenlake', 'lake', '#lake-canvas']]) {
    await withApp(t, `?lesson=${lesson}&seed=3&widget=${widget}`, async ({ page }) => {
      await waitForApp(page);
      await page.waitForSelector(selector);
      assert.equal(await page.locator('#lesson h2, #lesson .lesson-text, .lesson-nav').count(), 0, `${lesson}: ${widget} alone`);
    });
  }
  await withApp(t, '?lesson=qlearning&seed=3&widget=diagram', async ({ page }) => {
    await waitForApp(page);
    assert.match(await noticesText(page), /widget="diagram" is not valid/);
    assert.equal(await page.locator('[data-widget="training"]').count(), 1);
  });
});

test('the Share snippet sizes its iframe to the lesson, so nothing scrolls', async (t) => {
  await withApp(t, '?lesson=frozenlake&seed=2', async ({ page, base }) => {
    await waitForApp(page);
    await page.locator('.share summary').click();
    await page.getByLabel('Embed', { exact: true }).selectOption('lake');
    const snippet = await page.locator('#share-iframe').inputValue();
    assert.match(snippet, /widget=lake/);
    assert.match(snippet, /icepole:height/);
    // A course page with the snippet, from the same server.
    await page.setContent(`<!doctype html><link rel="icon" href="data:,"><body style="margin:0">${snippet}</body>`, { waitUntil: 'load' });
    const heights = () => page.evaluate(() => {
      const f = document.querySelector('iframe');
      return { frame: f.getBoundingClientRect().height, lesson: f.contentDocument.body.getBoundingClientRect().height };
    });
    // Once the lake is on screen, the frame is as tall as the lesson: nothing scrolls.
    await page.waitForFunction(() => {
      const f = document.querySelector('iframe');
      const d = f?.contentDocument;
      return d?.querySelector('#lake-canvas')
        && Math.abs(f.getBoundingClientRect().height - d.body.getBoundingClientRect().height) <= 2;
    }, null, { timeout: 15_000 });
    const grown = await heights();
    assert.ok(grown.frame > 300, `iframe ${grown.frame} px for ${grown.lesson} px of lesson`);
    // When the lesson grows shorter, so does the frame.
    await page.evaluate(() => {
      document.querySelector('iframe').contentDocument.querySelector('#lesson').style.display = 'none';
    });
    await page.waitForFunction((before) => document.querySelector('iframe').getBoundingClientRect().height < before - 100,
      grown.frame, { timeout: 15_000 });
    const shrunk = await heights();
    assert.ok(Math.abs(shrunk.frame - Math.ceil(shrunk.lesson)) <= 2, `iframe ${shrunk.frame} px for ${shrunk.lesson} px of lesson`);
    assert.ok(base);
  });
});

test('presenter mode enlarges the text; print shows the text and charts without controls', async (t) => {
  await withApp(t, '?lesson=qlearning&seed=1', async ({ page }) => {
    await waitForApp(page);
    const size = () => page.evaluate(() => parseFloat(getComputedStyle(document.querySelector('.app')).fontSize));
    const normal = await size();
    await page.getByRole('button', { name: 'Presenter mode' }).click();
    assert.equal(new URL(page.url()).searchParams.get('present'), '1');
    assert.ok(await size() >= normal * 1.3, 'presenter text is larger');
    await page.getByRole('button', { name: 'Presenter mode' }).click();
    await page.emulateMedia({ media: 'print' });
    assert.equal(await page.locator('.lesson-nav').isVisible(), false);
    // Every play or pause control: the lesson's own, and the comparison's Compare and Pause.
    const toggles = await page.locator('[data-shortcut="toggle"]').all();
    assert.ok(toggles.length >= 2);
    for (const toggle of toggles) assert.equal(await toggle.isVisible(), false);
    assert.ok(await page.locator('#returns-chart').isVisible());
    await page.waitForSelector('.lesson-text p');
    assert.ok(await page.locator('.lesson-text p').first().isVisible());
  });
});

test('keyboard shortcuts press Play, Step and Reset, list themselves, and leave fields alone', async (t) => {
  await withApp(t, '?lesson=frozenlake&seed=5&slippery=0', async ({ page }) => {
    await waitForApp(page);
    await page.keyboard.press('s');
    assert.match(await page.locator('#lake-status').innerText(), /^Step 1\./);
    await page.keyboard.press('p');
    await page.waitForFunction(() => /Pause/.test(document.querySelector('[data-shortcut="toggle"]').textContent));
    await page.keyboard.press('p');
    await page.keyboard.press('r');
    assert.match(await page.locator('#lake-status').innerText(), /^Step 0\./);
    // Typing an "s" in the seed field types it; it does not step.
    await page.getByLabel('Seed').focus();
    await page.keyboard.press('s');
    assert.match(await page.locator('#lake-status').innerText(), /^Step 0\./);
    await page.locator('#lake-canvas').focus();
    await page.keyboard.press('?');
    const dialog = page.getByRole('dialog', { name: 'Keyboard shortcuts' });
    assert.ok(await dialog.isVisible());
    assert.match(await dialog.innerText(), /P\s+Play or pause/);
    // While the list is open it holds the keyboard: S does not step the lake behind it.
    await page.keyboard.press('s');
    assert.match(await page.locator('#lake-status').innerText(), /^Step 0\./);
    await page.keyboard.press('Escape');
    assert.equal(await dialog.count(), 0);
    // Turned off (WCAG 2.1.4), the single keys press nothing until turned on again.
    await page.getByRole('button', { name: /Keyboard shortcuts/ }).click();
    await page.getByLabel(/Single-key shortcuts on/).uncheck();
    await page.keyboard.press('Escape');
    await page.locator('#lake-canvas').focus();
    await page.keyboard.press('s');
    await page.keyboard.press('?');
    assert.equal(await dialog.count(), 0);
    assert.match(await page.locator('#lake-status').innerText(), /^Step 0\./);
    await page.reload();
    await waitForApp(page);
    await page.keyboard.press('s');
    assert.match(await page.locator('#lake-status').innerText(), /^Step 0\./, 'off for the tab, reloads included');
    await page.getByRole('button', { name: /Keyboard shortcuts/ }).click();
    await page.getByLabel(/Single-key shortcuts on/).check();
    await page.keyboard.press('Escape');
    await page.locator('#lake-canvas').focus();
    await page.keyboard.press('s');
    assert.match(await page.locator('#lake-status').innerText(), /^Step 1\./);
  });
});

test('in presenter mode every canvas of every lesson has a caption', async (t) => {
  for (const lesson of ['mdp', 'frozenlake', 'planning', 'qlearning', 'cliffwalking', 'cartpole', 'dqn']) {
    await withApp(t, `?lesson=${lesson}&seed=1&present=1`, async ({ page }) => {
      await waitForApp(page);
      // A visible caption in the canvas's figure, or in a figure around that one.
      const uncaptioned = await page.evaluate(() => [...document.querySelectorAll('#lesson canvas')]
        .filter((c) => c.offsetParent !== null)
        .filter((c) => {
          for (let f = c.closest('figure'); f; f = f.parentElement?.closest('figure')) {
            const shown = [...f.querySelectorAll(':scope > figcaption')]
              .some((cap) => cap.offsetParent !== null && cap.textContent.trim() !== '');
            if (shown) return false;
          }
          return true;
        })
        .map((c) => c.id || c.className));
      assert.deepEqual(uncaptioned, [], `${lesson}: canvases without a caption`);
    });
  }
});

test('presenter mode captions every canvas with what it shows; the normal page does not', async (t) => {
  await withApp(t, '?lesson=qlearning&seed=2', async ({ page }) => {
    await waitForApp(page);
    const caption = page.locator('#returns-chart + .canvas-caption');
    assert.equal(await caption.isVisible(), false, 'a caption outside presenter mode');
    await page.getByRole('button', { name: /presenter/i }).first().click();
    await page.waitForSelector('.app.present');
    assert.ok(await caption.isVisible());
    assert.equal(await caption.innerText(), await page.locator('#returns-chart').getAttribute('aria-label'));
    assert.ok(await page.locator('#q-canvas + .canvas-caption').isVisible(), 'the lake has no caption');
    assert.deepEqual(await seriousAxeViolations(page), []);
  });
});
