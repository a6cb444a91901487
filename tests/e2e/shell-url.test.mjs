// The shell's URL state: a drawn seed written into the URL, notices for bad values, embed
// mode, the Share panel, replaceState on change, the phone layout and the render time.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { withApp, waitForApp, noticesText, seriousAxeViolations, appBaseUrl, browser, speedTarget, timingTest } from '../harness.mjs';

// Start the server and the browser at the top level, so their `after` hooks close them when
// the whole file is done rather than after the first test.
await appBaseUrl();
await browser();

test('with no seed in the URL, one is drawn and written into it', async (t) => {
  await withApp(t, '?lesson=frozenlake', async ({ page }) => {
    await waitForApp(page);
    await page.waitForFunction(() => /[?&]seed=\d+/.test(location.search));
    const query = new URL(page.url()).searchParams;
    assert.equal(query.get('lesson'), 'frozenlake');
    assert.match(query.get('seed'), /^\d+$/);
    assert.equal(query.get('map'), '4x4');
  });
});

test('bad URL values show notices that name the value and the default used', async (t) => {
  await withApp(t, '?lesson=qlearning&seed=5&alpha=2&gamma=abc&episodes=-1&map=SFXG&slippery=maybe&speed=0', async ({ page }) => {
    await waitForApp(page);
    const text = await noticesText(page);
    for (const expected of ['alpha="2"', 'using alpha=0.1', 'gamma="abc"', 'using gamma=0.95',
      'episodes="-1"', 'using episodes=2000', 'map="SFXG"', 'using map=4x4',
      'slippery="maybe"', 'using slippery=1', 'speed="0"', 'using speed=20']) {
      assert.ok(text.includes(expected), `notices lack ${expected}: ${text}`);
    }
    // The URL now carries the defaults actually used.
    const q = new URL(page.url()).searchParams;
    assert.equal(q.get('alpha'), '0.1');
    assert.equal(q.get('seed'), '5');
    await page.getByRole('button', { name: /dismiss the notice about alpha/i }).click();
    assert.ok(!(await noticesText(page)).includes('alpha="2"'));
  });
});

test('a typed map the core rejects gives a notice and the 4x4 map', async (t) => {
  await withApp(t, '?lesson=frozenlake&seed=1&map=SFF,FG', async ({ page }) => {
    await waitForApp(page);
    await page.waitForSelector('.notice');
    assert.match(await noticesText(page), /map="SFF,FG".*using map=4x4/);
    assert.match(await page.locator('#map-link-error').innerText(), /rectangular/);
  });
});

test('embed=1 shows the widgets alone and Share gives the link and an iframe', async (t) => {
  await withApp(t, '?lesson=qlearning&seed=11&embed=1', async ({ page }) => {
    await waitForApp(page);
    assert.equal(await page.locator('h1').count(), 0);
    assert.equal(await page.locator('nav').count(), 0);
    assert.equal(await page.locator('.q-learning h2').count(), 0);
    assert.ok(await page.locator('#q-canvas').isVisible());
  });
  await withApp(t, '?lesson=qlearning&seed=11', async ({ page }) => {
    await waitForApp(page);
    await page.locator('.share summary').click();
    const link = await page.locator('#share-link').inputValue();
    assert.match(link, /\?lesson=qlearning&seed=11&/);
    const iframe = await page.locator('#share-iframe').inputValue();
    assert.match(iframe, /^<iframe src="[^"]*embed=1"/);
  });
});

test('changing a control rewrites the URL without a new history entry', async (t) => {
  await withApp(t, '?lesson=frozenlake&seed=3', async ({ page }) => {
    await waitForApp(page);
    const before = await page.evaluate(() => history.length);
    await page.getByLabel(/slippery ice/i).uncheck();
    await page.waitForFunction(() => new URL(location.href).searchParams.get('slippery') === '0');
    await page.getByLabel('Map').selectOption('8x8');
    await page.waitForFunction(() => new URL(location.href).searchParams.get('map') === '8x8');
    assert.equal(await page.evaluate(() => history.length), before);
    // Navigation keeps the settings and switches lessons in place.
    await page.getByRole('link', { name: /Q-learning/ }).click();
    await page.waitForSelector('.q-learning');
    const q = new URL(page.url()).searchParams;
    assert.deepEqual([q.get('lesson'), q.get('map'), q.get('slippery'), q.get('seed')], ['qlearning', '8x8', '0', '3']);
  });
});

for (const lesson of ['mdp', 'frozenlake', 'planning', 'qlearning', 'cliffwalking']) {
  timingTest(`the ${lesson} lesson renders within a second and fits a 360 px phone`, async (t) => {
    await withApp(t, `?lesson=${lesson}&seed=2`, async ({ page }) => {
      await page.waitForSelector('.lesson-body');
      const ms = await page.evaluate(() => performance.now());
      t.diagnostic(`${lesson}: lesson on screen ${ms.toFixed(0)} ms after navigation`);
      speedTarget(t, `${lesson} lesson on screen after navigation`, ms, { target: 1000, sanity: 5000, unit: 'ms' });
      const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
      assert.ok(overflow <= 0, `the page is ${overflow} px wider than the phone`);
    }, { viewport: { width: 360, height: 740 } });
  });
}

test('the shell follows the dark theme and the projector width', async (t) => {
  await withApp(t, '?lesson=mdp&seed=2', async ({ page }) => {
    await waitForApp(page);
    const bg = await page.evaluate(() => getComputedStyle(document.body).backgroundColor);
    assert.equal(bg, 'rgb(13, 17, 23)');
    assert.deepEqual(await seriousAxeViolations(page), []);
  }, { colorScheme: 'dark', viewport: { width: 1920, height: 1080 } });
});

test('a shared computer starts clean; kept settings come back only when asked for', async (t) => {
  await withApp(t, '?lesson=qlearning&seed=77&alpha=0.3', async ({ page, base }) => {
    await waitForApp(page);
    // Not kept: the next visit starts from the lesson's defaults.
    await page.goto(base);
    await waitForApp(page);
    let q = new URL(page.url()).searchParams;
    assert.equal(q.get('lesson'), 'mdp');
    assert.notEqual(q.get('seed'), '77');
    assert.equal(await page.evaluate(() => localStorage.getItem('icepole.settings')), null);
    // Kept: a bare visit resumes them.
    await page.goto(`${base}?lesson=qlearning&seed=77&alpha=0.3`);
    await waitForApp(page);
    await page.getByLabel('Keep my settings in this browser').check();
    await page.goto(base);
    await waitForApp(page);
    await page.waitForSelector('.q-learning');
    q = new URL(page.url()).searchParams;
    assert.deepEqual([q.get('lesson'), q.get('seed'), q.get('alpha')], ['qlearning', '77', '0.3']);
    assert.ok(await page.getByLabel('Keep my settings in this browser').isChecked());
    // Restore lesson defaults keeps the lesson and the seed, and resets the rest.
    await page.getByRole('button', { name: 'Restore lesson defaults' }).click();
    q = new URL(page.url()).searchParams;
    assert.deepEqual([q.get('lesson'), q.get('seed'), q.get('alpha')], ['qlearning', '77', '0.1']);
    // Unchecking forgets them.
    await page.getByLabel('Keep my settings in this browser').uncheck();
    assert.equal(await page.evaluate(() => localStorage.getItem('icepole.settings')), null);
  });
});

test('damaged stored settings are reported and left as they are', async (t) => {
  await withApp(t, '?lesson=mdp&seed=3', async ({ page, base }) => {
    await waitForApp(page);
    await page.evaluate(() => {
      localStorage.setItem('icepole.keep-settings', '1');
      localStorage.setItem('icepole.settings', '?lesson=qlearning&alpha=banana&seed=4');
    });
    await page.goto(base);
    await waitForApp(page);
    await page.waitForSelector('.q-learning');
    assert.match(await noticesText(page), /alpha="banana" is not valid; using alpha=0.1/);
    assert.equal(await page.evaluate(() => localStorage.getItem('icepole.settings')), '?lesson=qlearning&alpha=banana&seed=4');
  });
});
