//! Finite-horizon value iteration on slippery 8x8 FrozenLake over its 200-step time limit.
//! Target: 1 ms or less.
//!
//! `cargo bench -p icepole --bench value_iteration -- --measurement-time 5`

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use icepole::agents::{discounted, finite_horizon};
use icepole::env::frozen_lake::FrozenLake;

fn bench(c: &mut Criterion) {
    let env = FrozenLake::eight_by_eight(true);
    c.bench_function("value_iteration/8x8_horizon_200", |b| {
        b.iter(|| black_box(finite_horizon(black_box(env.mdp()), 200)))
    });
    c.bench_function("value_iteration/8x8_gamma_0.99", |b| {
        b.iter(|| black_box(discounted(black_box(env.mdp()), 0.99)))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
