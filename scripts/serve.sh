#!/usr/bin/env bash
# Serves the app with live reload on http://127.0.0.1:8080, installing what is missing first.
# Extra arguments go to `trunk serve` (for example `--port 9000`).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PWD/tests/node_modules/.bin:$PATH"
scripts/install-tools.sh --no-browser
exec trunk serve "$@"
