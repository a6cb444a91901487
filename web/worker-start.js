// Starts the training worker: loads wasm-bindgen's no-modules script and its wasm. A failure
// to load is thrown from a task of its own, so that it reaches the page as the Worker's
// `error` event (a rejected promise alone would leave the page waiting for the worker).
importScripts('./icepole-worker.js');
// eslint-disable-next-line no-undef
wasm_bindgen({ module_or_path: './icepole-worker_bg.wasm' }).catch((error) => {
  setTimeout(() => {
    throw error;
  });
});
