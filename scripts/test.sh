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

# The release builds the end-to-end tests need, trunk's two bundles and the command line (the
# tests check the page against its runs: built for release, those take seconds, not the minutes
# a debug build's do), run in the background while the steps below build and test, and so do
# `cargo doc` and two clippy checks, given the release profile to keep them off the dev
# profile's build directory. Each side has build directories of its own, so neither waits
# on the other's lock, and each fills the core the other leaves idle (rustdoc, the test runs,
# wasm-opt's one thread). wasm32v1-none has no std at all: the core checking there proves no
# std crept in (a planted `std::env` fails it), and lints the code paths without the `std`
# feature, which no other step compiles.
release_log=$(mktemp)
release_started=$(date +%s)
setsid bash -c 'cargo build --release --locked -p icepole-cli && trunk build --release &&
  RUSTDOCFLAGS="-D warnings" cargo doc --release --workspace --no-deps --locked &&
  cargo clippy --release -p icepole --no-default-features --target wasm32v1-none --locked \
    -- -D warnings &&
  cargo clippy --release -p icepole -p icepole-worker --all-targets --locked \
    --target wasm32-unknown-unknown -- -D warnings' >"$release_log" 2>&1 &
release_pid=$!
trap 'kill -- -"$release_pid" 2>/dev/null || kill "$release_pid" 2>/dev/null || true' EXIT
# Waits for the background job, prints its log, and fails as it did.
wait_for_release_builds() {
  local rc=0
  wait "$release_pid" || rc=$?
  cat "$release_log"
  rm -f "$release_log"
  echo "(the background job ran for $(($(date +%s) - release_started)) s)"
  return "$rc"
}
# Clippy lints the workspace's crates as they compile for the tests, natively and for wasm32.
# `cargo clippy` is clippy-driver standing in for rustc on the workspace's crates of a check
# build, a build of its own: it checked every dependency again, 105-133 s natively and 90-115 s
# for wasm32 here. The same driver on the test builds lints the crates each build selects, code
# that fails a lint does not compile. The background's wasm32 clippy covers what they leave out:
# the core's benches and the worker crate (the web crate's build compiles the worker as a
# dependency, which clippy-driver does not lint).
linted() { RUSTC_WORKSPACE_WRAPPER="$(rustup which clippy-driver)" CLIPPY_ARGS=-Dwarnings "$@"; }
# `--benches`: the one kind of target `cargo clippy --all-targets` checks and `cargo test` does
# not build.
native_clippy_and_tests() {
  linted cargo test --workspace --locked --benches --no-run
  linted cargo test --workspace --locked
}
step "clippy (native) and cargo test" native_clippy_and_tests
# With the same driver as the test build, or cargo would compile the workspace's crates again.
step "python exports on gymnasium" linted scripts/check-python-exports.sh
# The browser tests are draws, short episodes and a few hundred updates, quick with the core
# unoptimised; the dev profile's opt-level 3 for the core is for the native training tests.
# Compiling the core's wasm32 test targets with it took 88 s here against 11 s, and the web
# crate's step then compiled the core a second time, 20 s more.
core_unoptimised=(--config 'profile.dev.package.icepole.opt-level=0')
step "clippy (wasm32) and wasm-pack test: core" linted wasm-pack test --headless --chrome \
  crates/icepole "${core_unoptimised[@]}"
step "clippy (wasm32) and wasm-pack test: web" linted wasm-pack test --headless --chrome web \
  "${core_unoptimised[@]}"
step "from the background: the release CLI, trunk build --release, cargo doc, no-std core, \
wasm32 clippy" wait_for_release_builds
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
