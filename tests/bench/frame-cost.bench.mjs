// What a frame costs the whole browser while a lesson animates: the CPU time of every Chromium
// process's threads (the page's main thread, the compositor, raster workers, and the viz
// compositor that draws the window, in software here, as on a machine without a GPU), per
// animation frame, read from /proc (Linux only) around a few seconds of frames. The frame rate
// alone hides this: on two cores a page can keep 60 fps at 28 ms of CPU per 16.7 ms frame,
// until anything else wants a core.
//
// Run by scripts/bench-browser.sh (`--test-name-pattern=frame`). The DQN lesson's figure includes
// the training worker's thread (DedicatedWorker).
import { readdirSync, readFileSync } from 'node:fs';
import { withApp, waitForApp, timingTest } from '../harness.mjs';

const TICKS_PER_MS = 100 / 1000;

/** CPU milliseconds so far of every thread of every Chromium process, by `pid:thread name`. */
function chromiumThreads() {
  const threads = new Map();
  for (const pid of readdirSync('/proc').filter((p) => /^\d+$/.test(p))) {
    let tasks;
    try {
      if (!/chrom/i.test(readFileSync(`/proc/${pid}/comm`, 'utf8'))) continue;
      tasks = readdirSync(`/proc/${pid}/task`);
    } catch {
      continue; // gone meanwhile
    }
    for (const tid of tasks) {
      try {
        const stat = readFileSync(`/proc/${pid}/task/${tid}/stat`, 'utf8');
        const name = stat.slice(stat.indexOf('(') + 1, stat.lastIndexOf(')'));
        const fields = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
        const ms = (Number(fields[11]) + Number(fields[12])) / TICKS_PER_MS;
        const key = `${pid}:${name}`;
        threads.set(key, (threads.get(key) ?? 0) + ms);
      } catch {
        // A thread that ended between the listing and the read.
      }
    }
  }
  return threads;
}

/** Counts animation frames for `ms` in the page; returns how many ran. */
const countFrames = (page, ms) => page.evaluate((ms) => new Promise((resolve) => {
  let frames = 0;
  const start = performance.now();
  const tick = (t) => {
    frames += 1;
    if (t - start < ms) requestAnimationFrame(tick);
    else resolve(frames);
  };
  requestAnimationFrame(tick);
}), ms);

/** Chromium's CPU per frame over `ms` of frames: the total and the five costliest threads. */
async function frameCost(t, label, page, ms = 3000) {
  const before = chromiumThreads();
  const frames = await countFrames(page, ms);
  const byThread = new Map();
  let total = 0;
  for (const [key, cpu] of chromiumThreads()) {
    const spent = cpu - (before.get(key) ?? 0);
    if (spent <= 0) continue;
    total += spent;
    const name = key.split(':')[1];
    byThread.set(name, (byThread.get(name) ?? 0) + spent);
  }
  const top = [...byThread].sort((a, b) => b[1] - a[1]).slice(0, 5)
    .map(([name, cpu]) => `${name} ${(cpu / frames).toFixed(1)}`).join(', ');
  const line = `[perf] ${label}: ${(total / frames).toFixed(1)} ms of Chromium's CPU per frame at ${(frames / (ms / 1000)).toFixed(1)} fps (${top})`;
  t.diagnostic(line);
  console.log(line);
}

/**
 * A benchmark of `label`: opens the app at `query`, presses `start` (a locator of the page),
 * lets half a second of frames pass, measures, then presses `stop` if there is one.
 */
function frameCostTest(name, label, query, start, stop) {
  timingTest(`frame cost: ${name}`, async (t) => {
    await withApp(t, query, async ({ page }) => {
      await waitForApp(page);
      await start(page).click();
      await page.waitForTimeout(500);
      await frameCost(t, label, page);
      if (stop) await stop(page).click();
    });
  });
}

const button = (name) => (page) => page.getByRole('button', { name });

for (const speed of [60, 1000]) {
  frameCostTest(`Q-learning training with drawing at ${speed} steps a second`,
    `Q-learning training at ${speed} steps a second`,
    `?lesson=qlearning&seed=3&slippery=1&speed=${speed}&episodes=20000`, button('Train'), button('Pause'));
}
frameCostTest('the CartPole random agent playing', 'CartPole random agent playing',
  '?lesson=cartpole&seed=3', button('Play random agent'), button('Pause'));
frameCostTest('the FrozenLake random agent at 1000 steps a second', 'FrozenLake random agent at 1000 steps a second',
  '?lesson=frozenlake&seed=9&speed=1000', button('Play'), button('Pause'));
frameCostTest('the DQN lesson training in a worker, drawing every 10th episode', 'DQN lesson training in a worker',
  '?lesson=dqn&seed=5&recipe=improved&draw_every=10', (page) => page.locator('.dqn-lesson .controls button').first());
// Ten seeds of each recipe in two workers: what drawing the small multiples and the tally costs
// the page's threads, the CPU the workers do not get on two cores.
frameCostTest('the DQN lesson\'s ten seeds of each recipe in workers', 'DQN ten seeds of each recipe in workers',
  '?lesson=dqn&seed=0', (page) => page.locator('.dqn-seeds').getByRole('button', { name: /^Train/ }),
  (page) => page.locator('.dqn-seeds').getByRole('button', { name: 'Cancel' }));
