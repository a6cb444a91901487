// See main_thread.rs. Kept short: this file is part of the page's first download.
let loading;
// The same module instance as the shell's lesson bundle, when it imported it already.
const load = (name) => (loading ??= import(new URL(name, document.baseURI).href)
  .then((m) => m.default().then(() => m)));
export function mainThreadWorker(name) {
  let loop = null, dead = false;
  const queued = [], w = {};
  const send = (data) => setTimeout(() => dead || w.onmessage?.({ data }));
  w.postMessage = (m) => {
    if (!dead) for (const r of loop ? loop.message(m, performance.now()) : (queued.push(m), [])) send(r);
  };
  w.terminate = () => { dead = true; loop?.free(); loop = null; };
  load(name).then((b) => {
    if (dead) return;
    loop = new b.JobLoop();
    send(b.ready_message());
    queued.splice(0).forEach(w.postMessage);
    const tick = (t) => {
      if (dead) return;
      const r = loop.frame(t);
      if (r) w.onmessage?.({ data: r });
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  }, (e) => setTimeout(() => dead || w.onerror?.({
    message: `the training code could not load (${e?.message ?? e})`, preventDefault() {},
  })));
  return w;
}
