// A training worker (a module worker) runs the second bundle's wasm. A failed init is thrown
// from a task of its own, so the page gets the Worker's `error` event, as for a failed import.
import init, { train_in_this_worker as train } from './icepole-more.js';

init().then(train).catch((e) => setTimeout(() => { throw e; }));
