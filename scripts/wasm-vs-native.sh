#!/usr/bin/env bash
# Times one DQN update (batch 64, 4-24-48-2, Huber, Adam) natively, in headless Chromium as the
# page's bundle builds it (web/tests/dqn_update_timing.rs, on the page's thread) and in a Web
# Worker as the training worker builds it (crates/icepole-worker/tests/update_timing.rs, built
# as the second bundle, whose wasm the workers run: opt-level z, the core at 2), one right after
# the other, several times, and prints each
# pair's ratio. The figures have to come from the same minute: this machine's speed drifts by
# up to two times from one minute to the next, which makes a ratio of figures taken at
# different times meaningless.
# Usage: scripts/wasm-vs-native.sh [pairs, default 4]
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PWD/tests/node_modules/.bin:$PATH"
export CHROMEDRIVER="${CHROMEDRIVER:-/usr/bin/chromedriver}"
pairs="${1:-4}"

bench=$(cargo bench -p icepole --bench nn --no-run --message-format=json 2>/dev/null |
  grep -o '"executable":"[^"]*"' | cut -d'"' -f4 | grep '/nn-' | head -1)
native() {
  "$bench" --bench nn/update_batch64_reused_tape --measurement-time 2 --warm-up-time 1 2>/dev/null |
    awk '/time:/ && !done { print $4; done = 1 }'
}
page() {
  wasm-pack test --headless --chrome --release web --test dqn_update_timing -- --nocapture 2>&1 |
    sed -n 's/^wasm: one batch-64 update.*median \([0-9.]*\) us.*/\1/p'
}
# The workers run the second bundle (`[profile.web-more]`: opt-level z, the core at 2); wasm-pack
# test knows only --release, so the environment and --config give the release profile those.
worker() {
  CARGO_PROFILE_RELEASE_OPT_LEVEL=z wasm-pack test --headless --chrome --release \
    crates/icepole-worker --test update_timing \
    --config 'profile.release.package.icepole.opt-level=2' -- --nocapture 2>&1 |
    sed -n 's/^worker: one batch-64 update.*median \([0-9.]*\) us.*/\1/p'
}
# Build both tests once, so that every timed run below only runs them.
page >/dev/null
worker >/dev/null

for _ in $(seq "$pairs"); do
  before=$(native)
  in_page=$(page)
  in_worker=$(worker)
  after=$(native)
  awk -v b="$before" -v p="$in_page" -v w="$in_worker" -v a="$after" 'BEGIN {
    n = (b + a) / 2
    printf "native %.1f us (criterion mean, before and after)  page %.1f us (ratio %.2f)  worker %.1f us (ratio %.2f), medians of 7 rounds\n", n, p, p / n, w, w / n
  }'
done
