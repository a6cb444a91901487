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
# Built for the whole workspace, as `cargo test --workspace` builds it (the same features), so
# after the tests it is already there; `cargo run -p` would build it and the core again.
cargo build --quiet --locked --workspace --example python_exports
"${CARGO_TARGET_DIR:-target}/debug/examples/python_exports" "$out"
"$venv/bin/python" scripts/check_python_exports.py "$out"
