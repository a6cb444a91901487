//! DQN training speed per environment step, updates included.
//!
//! The lesson's PyTorch code takes about 160 us per step here; the target is 50 times less.
//! `cargo bench -p icepole --bench dqn -- --measurement-time 5`

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use icepole::agents::dqn::{DqnConfig, DqnTrainer};
use icepole::rng::Pcg64;
use rand_core::SeedableRng;
use std::time::{Duration, Instant};

/// Times `slice` environment steps at a time over whole training runs: a run that finishes is
/// replaced by the next seed, so early (short, exploring) and late (long, greedy) episodes
/// are both in the average.
fn bench_recipe(c: &mut Criterion, name: &str, config: DqnConfig, slice: usize, warm_up: usize) {
    let mut group = c.benchmark_group("dqn");
    group.throughput(Throughput::Elements(slice as u64));
    group.sample_size(10);
    let mut seed = 0;
    let fresh = |seed: u64| {
        let mut t = DqnTrainer::new(config.clone(), Pcg64::seed_from_u64(seed)).unwrap();
        t.advance(warm_up).unwrap();
        t
    };
    let mut trainer = fresh(seed);
    group.bench_function(name, |b| {
        b.iter_custom(|iters| {
            let mut total = Duration::ZERO;
            for _ in 0..iters {
                if trainer.is_finished() {
                    seed += 1;
                    trainer = fresh(seed);
                }
                let start = Instant::now();
                trainer.advance(slice).unwrap();
                total += start.elapsed();
            }
            total
        })
    });
    group.finish();
}

fn bench(c: &mut Criterion) {
    bench_recipe(c, "lesson_recipe_1000_steps", DqnConfig::lesson(), 1000, 0);
    bench_recipe(
        c,
        "improved_recipe_200_steps",
        DqnConfig::improved(),
        200,
        600,
    );
}

criterion_group!(benches, bench);
criterion_main!(benches);
