// A training worker (a module worker) runs the second bundle's wasm. A failed init is thrown
// from a task of its own, so the page gets the Worker's `error` event, as for a failed import.
// The page passes its build's version (`?build=`): a bundle of another build (a deploy since
// the page opened) is refused, for its messages need not be the page's.
import init, * as bundle from './icepole-more.js';

const expected = new URL(import.meta.url).searchParams.get('build');
const refuse = () => {
  throw new Error('a newer version of icepole was published since this page loaded; reload the page');
};
(expected && bundle.ICEPOLE_BUILD && expected !== bundle.ICEPOLE_BUILD
  ? Promise.resolve().then(refuse)
  : init().then(bundle.train_in_this_worker)
).catch((e) => setTimeout(() => { throw e; }));
