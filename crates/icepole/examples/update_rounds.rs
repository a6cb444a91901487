//! The DQN-sized update of `benches/nn.rs`, timed in rounds: the best and the median round.
//!
//! On a shared machine a criterion mean mixes the code's speed with the neighbours' load,
//! which here moves it by up to half again from one minute to the next. A round is 500
//! updates (about 12 ms), so the fastest of 40 rounds is what the code does when it has the
//! core to itself, and the median what it did on the way.
//!
//! `cargo run --release -p icepole --example update_rounds`

#[path = "../benches/common/update_workload.rs"]
mod update_workload;

use std::time::Instant;
use update_workload::UpdateWorkload;

const ROUNDS: usize = 40;
const UPDATES_PER_ROUND: usize = 500;

fn main() {
    let mut workload = UpdateWorkload::new();
    for _ in 0..UPDATES_PER_ROUND {
        workload.update();
    }
    let mut rounds: Vec<f64> = (0..ROUNDS)
        .map(|_| {
            let start = Instant::now();
            for _ in 0..UPDATES_PER_ROUND {
                std::hint::black_box(workload.update());
            }
            start.elapsed().as_secs_f64() / UPDATES_PER_ROUND as f64 * 1e6
        })
        .collect();
    rounds.sort_by(f64::total_cmp);
    println!(
        "one update, batch 64, 4-24-48-2: best round {:.1} us, median round {:.1} us ({ROUNDS} rounds of {UPDATES_PER_ROUND})",
        rounds[0],
        rounds[ROUNDS / 2]
    );
}
