#!/usr/bin/env bash
# The browser benchmarks (tests/bench/): the app's figures that take minutes to measure, each
# printed as a `[perf]` line beside the command line's time for the same runs, and what a frame
# of a lesson's animation costs the browser's threads (frame-cost.bench.mjs). Not part of the
# test command, which checks the same behaviour on fewer seeds. Builds the release app and CLI
# first, unless ICEPOLE_DIST names an app already built. Arguments go to `node --test`, for
# example `--test-name-pattern=500`; ICEPOLE_DQN_SEEDS and ICEPOLE_BENCH_SEED pick the seeds
# (tests/bench/workers.bench.mjs), ICEPOLE_STRICT_TARGETS=1 makes the targets binding.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PWD/tests/node_modules/.bin:$PATH"
export CHROMEDRIVER=/usr/bin/chromedriver
scripts/install-tools.sh
[ -n "${ICEPOLE_DIST:-}" ] || trunk build --release
cargo build --release --locked -p icepole-cli
export ICEPOLE_CLI="${ICEPOLE_CLI:-target/release/icepole}"
cd tests && node --test --test-concurrency=1 --test-reporter=spec "$@" bench/*.bench.mjs
