//! CartPole steps per second (the target: 14 million, 100 times Gymnasium's ~140,000 here).
//!
//! `cargo bench -p icepole --bench cart_pole -- --measurement-time 3`

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use icepole::env::Environment;
use icepole::env::cart_pole::{CartPole, Push};
use icepole::rng::Pcg64;
use rand_core::SeedableRng;
use std::hint::black_box;

const STEPS: u64 = 10_000;

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("cart_pole");
    group.throughput(Throughput::Elements(STEPS));
    let mut rng = Pcg64::seed_from_u64(0);
    let mut env = CartPole::default();
    env.reset(&mut rng);
    // Alternating pushes keep episodes long; a reset on termination keeps the state sane.
    group.bench_function("step_10k", |b| {
        b.iter(|| {
            for t in 0..STEPS {
                let action = if t % 2 == 0 { Push::Left } else { Push::Right };
                let step = env.step(black_box(action), &mut rng);
                if step.terminated {
                    env.reset(&mut rng);
                }
            }
        })
    });
    let mut env = CartPole::v1();
    env.reset(&mut rng);
    group.bench_function("v1_step_10k_with_resets", |b| {
        b.iter(|| {
            for t in 0..STEPS {
                let action = if (t / 3) % 2 == 0 {
                    Push::Left
                } else {
                    Push::Right
                };
                let step = env.step(black_box(action), &mut rng);
                if step.terminated || step.truncated {
                    env.reset(&mut rng);
                }
            }
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
