#!/usr/bin/env bash
# Checks that the page's Python exports print what the page printed: writes them for a set of
# seeds, maps and settings, then runs each on Gymnasium and NumPy in a virtual environment of
# the project's own (.venv-ref, made once and kept; docs/toolchain.md says why these pins).
set -euo pipefail
cd "$(dirname "$0")/.."
venv=.venv-ref
if [ ! -x "$venv/bin/python" ] || ! "$venv/bin/python" -c 'import gymnasium, numpy' 2>/dev/null; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet --disable-pip-version-check "gymnasium==1.4.0" "numpy==2.4.6"
fi
out=target/python-exports
rm -rf "$out"
cargo run --quiet --locked -p icepole-lessons --example python_exports -- "$out"
"$venv/bin/python" scripts/check_python_exports.py "$out"
