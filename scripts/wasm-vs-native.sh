#!/usr/bin/env bash
# Times one DQN update (batch 64, 4-24-48-2, Huber, Adam) natively and in headless Chromium,
# one right after the other, several times, and prints each pair's ratio. The two figures have to
# come from the same minute: this machine's speed drifts by up to two times from one minute to
# the next, which makes a ratio of figures taken at different times meaningless.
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
wasm() {
  wasm-pack test --headless --chrome --release web --test dqn_update_timing -- --nocapture 2>&1 |
    sed -n 's/^wasm: one batch-64 update.*median \([0-9.]*\) us.*/\1/p'
}
wasm >/dev/null # builds the test once, so that every timed run below only runs it

for _ in $(seq "$pairs"); do
  before=$(native)
  in_wasm=$(wasm)
  after=$(native)
  awk -v b="$before" -v w="$in_wasm" -v a="$after" 'BEGIN {
    n = (b + a) / 2
    printf "native %.1f us (criterion mean, before and after)  wasm %.1f us (median of 7 rounds)  ratio %.2f\n", n, w, w / n
  }'
done
