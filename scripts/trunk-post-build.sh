#!/usr/bin/env bash
# Trunk's post-build hook: lists every file of the build in precache.json, with a version made
# from their contents, and writes that version into the service worker, so each build is a new
# worker that caches exactly its own files (web/offline/sw.js says why).
set -euo pipefail
dir="${TRUNK_STAGING_DIR:?run by trunk}"
cd "$dir"
files=$(find . -type f ! -name precache.json ! -name sw.js | sed 's|^\./||' | LC_ALL=C sort)
version=$(for f in $files; do sha256sum "$f"; done | sha256sum | cut -c1-16)
{
  printf '{"version":"%s","files":[' "$version"
  printf '"./"'
  for f in $files; do printf ',"%s"' "$f"; done
  printf ']}\n'
} > precache.json
sed -i "s/__ICEPOLE_VERSION__/$version/" sw.js
