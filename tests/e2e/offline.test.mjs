// Offline: after the first visit the app loads and runs with no network, every lesson included
// (the second bundle, the lessons' text, the Python templates); a new build replaces the cached
// one whole. The page is served under a sub-path, as a course site would serve it.
import { test, after } from 'node:test';
import assert from 'node:assert/strict';
import { cp, mkdtemp, readFile, rm, writeFile } from 'node:fs/promises';
import { execFileSync } from 'node:child_process';
import os from 'node:os';
import path from 'node:path';
import { browser, distDir, repoRoot } from '../harness.mjs';
import { serveDist } from '../static-server.mjs';

const { server, base, serve } = await serveDist(distDir, '/course/icepole/');
const scratch = await mkdtemp(path.join(os.tmpdir(), 'icepole-offline-'));
after(async () => {
  server.close();
  await rm(scratch, { recursive: true, force: true });
});

/** Waits until the worker controls the page and its cache holds every file of precache.json. */
async function cached(page) {
  return page.evaluate(async () => {
    await navigator.serviceWorker.ready;
    const { version, files } = await (await fetch('precache.json')).json();
    for (let i = 0; i < 200; i += 1) {
      const cache = await caches.open(`icepole-${version}`);
      if ((await cache.keys()).length >= files.length && navigator.serviceWorker.controller) break;
      await new Promise((r) => setTimeout(r, 100));
    }
    return { version, names: await caches.keys() };
  });
}

/**
 * A new build of the app in `scratch/name`: the built one with another text, so another
 * version, finished by the same post-build hook as Trunk's.
 */
async function newerBuild(name) {
  const next = path.join(scratch, name);
  await cp(distDir, next, { recursive: true });
  const intro = path.join(next, 'content', 'mdp', 'intro.html');
  await writeFile(intro, `${await readFile(intro, 'utf8')}<p id="new-build">A newer build.</p>\n`);
  await cp(path.join(repoRoot, 'web', 'offline', 'sw.js'), path.join(next, 'sw.js'));
  execFileSync('bash', [path.join(repoRoot, 'scripts', 'trunk-post-build.sh')], {
    env: { ...process.env, TRUNK_STAGING_DIR: next },
  });
  return next;
}

const pageBuild = (page) => page.evaluate(() => document.querySelector('meta[name=icepole-build]').content);

test('after one visit every lesson opens offline, and a new build replaces the old cache', async () => {
  const context = await (await browser()).newContext({ serviceWorkers: 'allow' });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  try {
    await page.goto(`${base}?lesson=mdp&seed=1`);
    await page.waitForSelector('[data-app-ready]');
    const first = await cached(page);
    assert.deepEqual(first.names, [`icepole-${first.version}`]);

    await context.setOffline(true);
    // Each lesson opened afresh from the cache: the page, its bundle, its text and a drawing (a canvas, or the MDP's diagram).
    for (const lesson of ['mdp', 'frozenlake', 'planning', 'qlearning', 'cliffwalking', 'cartpole', 'dqn']) {
      await page.goto(`${base}?lesson=${lesson}&seed=2`);
      await page.waitForSelector('#lesson .lesson-text p', { timeout: 10_000 });
      await page.waitForFunction(() => [...document.querySelectorAll('#lesson canvas, #lesson svg')].some((c) => c.getBoundingClientRect().height > 0), null, { timeout: 10_000 })
        .catch(() => assert.fail(`${lesson}: no drawing shown offline`));
    }
    await page.goto(`${base}?lesson=qlearning&seed=2`);
    await page.waitForSelector('.q-learning .lesson-text p');
    // The second bundle, its lesson's text and a code panel's template, all from the cache.
    await page.getByRole('link', { name: 'Deep Q-network (DQN)' }).click();
    await page.waitForSelector('.dqn-lesson canvas.survival', { timeout: 10_000 });
    await page.waitForSelector('.dqn-lesson .lesson-text p');
    await page.getByRole('link', { name: 'FrozenLake' }).click();
    await page.locator('#lake-code summary').click();
    await page.waitForSelector('#lake-code pre.code');
    await context.setOffline(false);

    serve(await newerBuild('next'));
    await page.goto(`${base}?lesson=mdp&seed=1`);
    await page.waitForSelector('[data-app-ready]');
    await page.evaluate(() => navigator.serviceWorker.getRegistration().then((r) => r.update()));
    let second;
    for (let i = 0; i < 50; i += 1) {
      second = await cached(page);
      if (second.version !== first.version && second.names.length === 1) break;
      await page.waitForTimeout(200);
    }
    assert.notEqual(second.version, first.version, 'the new build is a new version');
    assert.deepEqual(second.names, [`icepole-${second.version}`], 'the old cache is gone');
    await context.setOffline(true);
    await page.reload();
    await page.waitForSelector('#new-build');
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('a tab left open across a deploy refuses the new build\'s code and offers a reload', async () => {
  serve(distDir);
  const context = await (await browser()).newContext();
  const page = await context.newPage();
  try {
    await page.goto(`${base}?lesson=mdp&seed=1`);
    await page.waitForSelector('[data-app-ready]');
    const old = await pageBuild(page);
    assert.match(old, /^[0-9a-f]{16}$/, 'the post-build hook stamped the page');
    const next = await newerBuild('deploy');
    serve(next);
    // A lesson of the second bundle, first opened after the deploy: the bundle is the new build's.
    await page.getByRole('link', { name: 'FrozenLake' }).click();
    const alert = page.getByRole('alert').filter({ hasText: 'newer version of icepole' });
    await alert.waitFor();
    assert.equal(await page.locator('.lesson-bundle *').count(), 0, 'nothing of the new build runs in the old page');
    await alert.getByRole('button', { name: 'Reload the page' }).click();
    await page.waitForSelector('#new-build, .frozen-lake, [data-app-ready]');
    await page.waitForFunction(() => document.querySelector('.lesson-bundle')?.childElementCount > 0);
    assert.match(page.url(), /lesson=frozenlake/, 'the reload keeps the lesson and its settings');
    assert.notEqual(await pageBuild(page), old, 'the reloaded page is the new build');

    // A worker started after a deploy refuses the new bundle: the page trains on its own
    // thread, with its own build's code, and says why.
    serve(distDir);
    await page.goto(`${base}?lesson=dqn&seed=5&recipe=improved`);
    await page.waitForSelector('.dqn-lesson canvas.survival');
    serve(next);
    await page.getByRole('button', { name: 'Train', exact: true }).click();
    await page.waitForFunction(() => /main thread.*newer version of icepole/.test(document.querySelector('#dqn-backend').textContent), null, { timeout: 15_000 });
    await page.waitForFunction(() => /Episode [1-9]/.test(document.querySelector('.dqn-status').textContent));
  } finally {
    await context.close();
  }
});
