// icepole's service worker: after the first visit the app loads and runs with no network.
//
// Every build writes precache.json beside this file (scripts/trunk-post-build.sh): the list of
// every file the page can load, and a version made from their contents, which is also written
// into this file below so that a new build is a new worker. Installing a version fetches all of
// its files into a cache of its own, at once; activating it deletes the older caches. Requests
// go to the network first (revalidating anything the browser's HTTP cache holds) and fall back
// to the cache, so online a page always gets one build, the server's, and offline it gets one
// build, the cached one: never a mix. A tab left open across a new deploy that then opens a
// lesson of the second bundle for the first time, or starts a training worker, would fetch the
// new build's code into its old page: the page and the bundle carry their build's version, and
// the page refuses another's and offers a reload (web/src/platform/build.rs).
const VERSION = '__ICEPOLE_VERSION__';
const CACHE = `icepole-${VERSION}`;

self.addEventListener('install', (event) => {
  event.waitUntil((async () => {
    const response = await fetch('precache.json', { cache: 'no-store' });
    const { files } = await response.json();
    const cache = await caches.open(CACHE);
    await cache.addAll(files.map((file) => new Request(file, { cache: 'no-store' })));
    await self.skipWaiting();
  })());
});

self.addEventListener('activate', (event) => {
  event.waitUntil((async () => {
    for (const name of await caches.keys()) {
      if (name.startsWith('icepole-') && name !== CACHE) await caches.delete(name);
    }
    await self.clients.claim();
  })());
});

self.addEventListener('fetch', (event) => {
  const request = event.request;
  if (request.method !== 'GET' || new URL(request.url).origin !== self.location.origin) return;
  event.respondWith((async () => {
    try {
      // Online, every file is checked with the server (a 304 when unchanged), so the browser's
      // HTTP cache cannot pair a file of the last build with the page of this one (the second
      // bundle's names carry no content hash). A navigation cannot take options; the page is
      // fetched as it is.
      return await (request.mode === 'navigate' ? fetch(request) : fetch(request, { cache: 'no-cache' }));
    } catch (offline) {
      const cache = await caches.open(CACHE);
      // A lesson's address carries its settings in the query; the page is index.html.
      const cached = request.mode === 'navigate'
        ? await cache.match('index.html')
        : await cache.match(request, { ignoreSearch: true });
      if (cached) return cached;
      throw offline;
    }
  })());
});
