// See main_thread.rs. Kept short: this file is part of the page's first download.
let loading;
const load = (src, wasm) => (loading ??= new Promise((ok, fail) => {
  const tag = document.createElement('script');
  tag.src = src;
  // eslint-disable-next-line no-undef
  tag.onload = () => wasm_bindgen({ module_or_path: wasm }).then(() => ok(wasm_bindgen), fail);
  tag.onerror = () => fail(new Error(`${src} could not be loaded`));
  document.head.append(tag);
}));
export function mainThreadWorker(src, wasm) {
  let loop = null, dead = false;
  const queued = [], w = {};
  const send = (data) => setTimeout(() => dead || w.onmessage?.({ data }));
  w.postMessage = (m) => {
    if (!dead) for (const r of loop ? loop.message(m, performance.now()) : (queued.push(m), [])) send(r);
  };
  w.terminate = () => { dead = true; loop?.free(); loop = null; };
  load(src, wasm).then((b) => {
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
