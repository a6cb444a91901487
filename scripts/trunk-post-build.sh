#!/usr/bin/env bash
# Trunk's post-build hook: lists every file of the build in precache.json, with a version made
# from their contents, and writes that version into the service worker, so each build is a new
# worker that caches exactly its own files (web/offline/sw.js says why). The same version is
# stamped into the page and into the second bundle's module, so that a page left open across a
# deploy can tell that the bundle it fetches now belongs to another build, and refuse to mix
# them (web/src/app/lesson_bundle.rs). Running it again on its own output gives the same result.
# First, in a release build, the JavaScript glue and our own snippets lose their comments and
# indentation (scripts/strip-js-glue.mjs; 2.4 KB gzipped), with the page's integrity hash to match.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
dir="${TRUNK_STAGING_DIR:?run by trunk}"
cd "$dir"
bundle=icepole-more.js
if [ "${TRUNK_PROFILE:-}" = release ]; then
  if command -v node >/dev/null; then
    mapfile -t snippets < <(find snippets -name '*.js' 2>/dev/null)
    node "$here/strip-js-glue.mjs" --page index.html icepole-web-*.js "$bundle" "${snippets[@]}"
  else
    echo "trunk-post-build: no node, so the JavaScript glue stays as wasm-bindgen wrote it" >&2
  fi
fi
stamp_line='export const ICEPOLE_BUILD'
# Unstamped first, so that the version depends on the build's contents alone.
sed -i "/^$stamp_line = /d" "$bundle"
# (Minified, the tag may have lost its quotes and its empty content attribute.)
sed -E -i 's/<meta name="?icepole-build"?( content=("[^"]*"|[^ >]*))?/<meta name="icepole-build" content=""/' index.html
files=$(find . -type f ! -name precache.json ! -name sw.js | sed 's|^\./||' | LC_ALL=C sort)
version=$(for f in $files; do sha256sum "$f"; done | sha256sum | cut -c1-16)
{
  printf '{"version":"%s","files":[' "$version"
  printf '"./"'
  for f in $files; do printf ',"%s"' "$f"; done
  printf ']}\n'
} > precache.json
sed -i "s/__ICEPOLE_VERSION__/$version/" sw.js
printf '%s = "%s";\n' "$stamp_line" "$version" >> "$bundle"
sed -i "s/<meta name=\"icepole-build\" content=\"\"/<meta name=\"icepole-build\" content=\"$version\"/" index.html
grep -q "content=\"$version\"" index.html || { echo "index.html has no icepole-build meta" >&2; exit 1; }
