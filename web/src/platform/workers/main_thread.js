// The worker's module on the page's main thread, for where Web Workers are unavailable, as an
// object that behaves like a Worker to the runner: `postMessage`, `terminate`, `onmessage`,
// `onerror`. The module's script (wasm-bindgen's no-modules build, whose `wasm_bindgen` is a
// global `let`) is added to the page once, on first use; each runner then gets a `JobLoop`
// of its own, whose replies are delivered from a later task (as a worker's would be) and whose
// slices run once per animation frame, within the frame budget the loop keeps itself.

let loading;

function load(script, wasm) {
  loading ??= new Promise((resolve, reject) => {
    const tag = document.createElement('script');
    tag.src = script;
    tag.onload = () => {
      // eslint-disable-next-line no-undef
      wasm_bindgen({ module_or_path: wasm }).then(() => resolve(wasm_bindgen), reject);
    };
    tag.onerror = () => reject(new Error(`${script} could not be loaded`));
    document.head.append(tag);
  });
  return loading;
}

export function mainThreadWorker(script, wasm) {
  let jobLoop = null;
  let dead = false;
  const queued = [];
  const worker = { onmessage: null, onerror: null };
  const deliver = (data) => setTimeout(() => !dead && worker.onmessage?.({ data }));
  worker.postMessage = (bytes) => {
    if (dead) return;
    if (!jobLoop) {
      queued.push(bytes);
      return;
    }
    for (const reply of jobLoop.message(bytes, performance.now())) deliver(reply);
  };
  worker.terminate = () => {
    dead = true;
    jobLoop?.free();
    jobLoop = null;
  };
  load(script, wasm).then((bindings) => {
    if (dead) return;
    jobLoop = new bindings.JobLoop();
    deliver(bindings.ready_message());
    queued.splice(0).forEach(worker.postMessage);
    const tick = (t) => {
      if (dead) return;
      const report = jobLoop.frame(t);
      if (report) worker.onmessage?.({ data: report });
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  }, (error) => {
    const message = `the training code could not load (${error?.message ?? error})`;
    setTimeout(() => !dead && worker.onerror?.({ message, preventDefault() {} }));
  });
  return worker;
}
