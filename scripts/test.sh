#!/usr/bin/env bash
# Runs every check and test icepole has, stopping at the first failure. Installs whatever is
# missing first (scripts/install-tools.sh), so it works on a fresh machine; warm, it only checks.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PWD/tests/node_modules/.bin:$PATH"
export CHROMEDRIVER=/usr/bin/chromedriver
export CARGO_TERM_COLOR="${CARGO_TERM_COLOR:-auto}"

started=$(date +%s)
timings=()
step() { # name command...
  local name=$1 t0
  shift
  printf '\n\033[1m==> %s\033[0m\n' "$name"
  t0=$(date +%s)
  "$@"
  timings+=("$(printf '%5ss  %s' "$(($(date +%s) - t0))" "$name")")
}

step "install tools" scripts/install-tools.sh
step "cargo fmt --check" cargo fmt --all --check
# No module may import one that imports it back (the checker first checks itself).
step "module cycles" bash -c 'python3 scripts/check-module-cycles.py --self-test && python3 scripts/check-module-cycles.py'
step "clippy (native)" cargo clippy --workspace --all-targets --locked -- -D warnings
step "clippy (wasm32)" cargo clippy -p icepole -p icepole-web -p icepole-worker --all-targets --locked \
  --target wasm32-unknown-unknown -- -D warnings
# wasm32v1-none has no std at all: the core building there proves no std crept in.
step "core builds without std" cargo build -p icepole --locked --no-default-features --target wasm32v1-none
step "cargo doc" env RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --locked
step "cargo test" cargo test --workspace --locked
step "python exports on gymnasium" scripts/check-python-exports.sh
# The core's browser tests are draws and short episodes, quick unoptimised; the dev profile's
# opt-level 3 for the core is for the native training tests, and compiling the core's test
# targets with it for wasm32 took 88 s here against 11 s.
step "wasm-pack test: core" wasm-pack test --headless --chrome crates/icepole \
  --config 'profile.dev.package.icepole.opt-level=0'
step "wasm-pack test: web" wasm-pack test --headless --chrome web
step "trunk build --release" trunk build --release
# The end-to-end tests check the page against the command line's runs: built for release, those
# take seconds, not the minutes a debug build's do.
step "release CLI" cargo build --release --locked -p icepole-cli
# The tests that time the page (tests/harness.mjs's timingTest: a `[perf]` line, or a check of
# the gaps between frames) run first, one at a time, so that nothing else competes for the
# machine's two cores while they measure; then the others, two files at a time, since they
# mostly wait on the page. The longer measurements are the browser benchmarks'
# (scripts/bench-browser.sh), not this command's.
e2e() { # concurrency timing|untimed [node --test options...]
  (cd tests && ICEPOLE_E2E="$2" ICEPOLE_CLI=target/release/icepole node --test \
    --test-concurrency="$1" --test-reporter=spec "${@:3}" e2e/)
}
step "end-to-end tests: timing" e2e 1 timing --test-name-pattern='^timing: '
step "end-to-end tests: the rest" e2e 2 untimed

printf '\n\033[1mAll checks passed in %ss:\033[0m\n' "$(($(date +%s) - started))"
printf '%s\n' "${timings[@]}"
