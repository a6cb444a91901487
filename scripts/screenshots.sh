#!/usr/bin/env bash
# Makes the README's screenshots (docs/screenshots/*.png) from a fresh release build. Run it by
# hand when the look of a lesson changes, look at every picture, and commit the ones that are
# right; the test command never rewrites them.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PWD/tests/node_modules/.bin:$PATH"
scripts/install-tools.sh
trunk build --release
node tests/screenshots.mjs
