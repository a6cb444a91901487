// The README's screenshots, made from the release build (dist/) by `scripts/screenshots.sh`:
// every lesson in a state worth showing, at a laptop's width in the light theme, plus a phone in
// the dark theme and a projector. Writes docs/screenshots/*.png; prints each file it wrote.
import { mkdir } from 'node:fs/promises';
import { existsSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { chromiumArgs, serveDist } from './static-server.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const repoRoot = path.resolve(here, '..');
const distDir = process.env.ICEPOLE_DIST ?? path.join(repoRoot, 'dist');
const out = path.join(repoRoot, 'docs', 'screenshots');

if (!existsSync(path.join(distDir, 'index.html'))) {
  console.error(`no release build at ${distDir}: run \`trunk build --release\` first`);
  process.exit(1);
}
await mkdir(out, { recursive: true });
const { server, base } = await serveDist(distDir, '/icepole/');
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
  args: chromiumArgs,
});

const laptop = { viewport: { width: 1280, height: 900 }, colorScheme: 'light' };
const phoneDark = { viewport: { width: 360, height: 740 }, colorScheme: 'dark', deviceScaleFactor: 2 };
const projector = { viewport: { width: 1920, height: 1080 }, colorScheme: 'light' };

/** Opens `query`, runs `prepare(page)`, scrolls `selector` to the top and saves `name`.png. */
async function shot(name, query, { context = laptop, prepare = async () => {}, selector } = {}) {
  const ctx = await browser.newContext({ ...context, reducedMotion: 'reduce' });
  const page = await ctx.newPage();
  await page.goto(`${base}${query}`, { waitUntil: 'load' });
  await page.waitForSelector('[data-app-ready]');
  await page.waitForLoadState('networkidle');
  await prepare(page);
  if (selector) await page.locator(selector).evaluate((e) => e.scrollIntoView({ block: 'start' }));
  await page.waitForTimeout(400);
  const file = path.join(out, `${name}.png`);
  await page.screenshot({ path: file });
  console.log(`wrote ${path.relative(repoRoot, file)}`);
  await ctx.close();
}

const step = (page, times) => (async () => {
  for (let i = 0; i < times; i += 1) await page.getByRole('button', { name: 'Step', exact: true }).click();
})();

try {
  await shot('mdp', '?lesson=mdp&seed=12&gamma=0.9', {
    prepare: async (page) => {
      await step(page, 6);
      await page.getByLabel("Show value iteration's values and greedy policy").check();
    },
    selector: '.mdp-widget',
  });
  await shot('frozenlake', '?lesson=frozenlake&seed=4&slippery=1', {
    prepare: async (page) => {
      await page.locator('#lake-canvas').focus();
      for (let i = 0; i < 40; i += 1) {
        await page.keyboard.press('ArrowRight');
        if (/but the ice slid it/.test(await page.locator('#lake-status').innerText())) break;
      }
      await page.getByLabel('Show the text render').check();
    },
    selector: '.lake-widget',
  });
  const trained = async (page) => {
    await page.getByRole('button', { name: 'Reset' }).click();
    await page.getByRole('button', { name: /^Fast/ }).click();
    await page.waitForFunction(() => /2000 of 2000/.test(document.getElementById('q-summary').textContent));
  };
  await shot('qlearning', '?lesson=qlearning&seed=7&slippery=1', { prepare: trained, selector: '.q-widget' });
  await shot('qlearning-charts', '?lesson=qlearning&seed=7&slippery=1', { prepare: trained, selector: '.charts' });
  await shot('cartpole', '?lesson=cartpole&seed=3', {
    prepare: async (page) => {
      await page.getByRole('button', { name: 'Run 100 episodes' }).click();
      await step(page, 8);
    },
    selector: '.cart-pole-stage',
  });
  await shot('dqn', '?lesson=dqn&seed=5&recipe=improved&draw_every=10', {
    prepare: async (page) => {
      await page.locator('.dqn-lesson .controls button').first().click();
      await page.waitForFunction(() => /Solved after \d+ trials/.test(document.querySelector('.dqn-log').textContent), null, { timeout: 120_000 });
      await page.getByRole('button', { name: 'Watch the greedy policy' }).click();
      await page.waitForTimeout(1500);
    },
    selector: '.dqn-stage',
  });
  await shot('phone-dark', '?lesson=frozenlake&seed=4&slippery=0', { context: phoneDark });
  await shot('projector', '?lesson=qlearning&seed=7&slippery=0', { context: projector, prepare: trained, selector: '.q-widget' });
} finally {
  await browser.close();
  server.close();
}
