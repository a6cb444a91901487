//! One DQN-sized update (batch 64, 4-24-48-2: forward, backward, Adam) and the design
//! alternatives measured against it.
//!
//! `cargo bench -p icepole --bench nn -- --measurement-time 3`

use criterion::{Criterion, criterion_group, criterion_main};
use icepole::nn::{Matrix, Tape};
use std::hint::black_box;

#[path = "common/update_workload.rs"]
mod update_workload;

use update_workload::{BATCH, UpdateWorkload};

fn bench_update(c: &mut Criterion) {
    let mut s = UpdateWorkload::new();
    c.bench_function("nn/update_batch64_reused_tape", |b| b.iter(|| s.update()));
    // Alternative: a fresh tape (and fresh buffers) for every update.
    let mut s = UpdateWorkload::new();
    c.bench_function("nn/update_batch64_fresh_tape", |b| {
        b.iter(|| s.update_on(&mut Tape::new(), &mut Vec::new()))
    });
    let s = UpdateWorkload::new();
    let mut buffers = icepole::nn::Activations::default();
    let one = Matrix::from_fn(1, 4, |_, c| c as f64 * 0.01);
    c.bench_function("nn/predict_one_state", |b| {
        b.iter(|| {
            black_box(
                s.net
                    .predict(black_box(&one), &mut buffers)
                    .unwrap()
                    .as_slice()[0],
            )
        })
    });
    c.bench_function("nn/predict_batch64", |b| {
        b.iter(|| {
            black_box(
                s.net
                    .predict(black_box(&s.batches[0].x), &mut buffers)
                    .unwrap()
                    .as_slice()[0],
            )
        })
    });
}

/// Would f32 pay? The same forward products (64x4·4x24, 64x24·24x48, 64x48·48x2, as x·Wᵀ) in
/// f32 and f64 with the same loop.
fn bench_precision(c: &mut Criterion) {
    fn layer<T: Copy + Default + core::ops::Mul<Output = T> + core::ops::Add<Output = T>>(
        input: &[T],
        w: &[T],
        k: usize,
        n: usize,
        out: &mut Vec<T>,
    ) {
        out.clear();
        out.resize(BATCH * n, T::default());
        for i in 0..BATCH {
            let a = &input[i * k..(i + 1) * k];
            for j in 0..n {
                let b = &w[j * k..(j + 1) * k];
                let mut acc = [T::default(); 4];
                for (x4, y4) in a.chunks_exact(4).zip(b.chunks_exact(4)) {
                    for q in 0..4 {
                        acc[q] = acc[q] + x4[q] * y4[q];
                    }
                }
                out[i * n + j] = (acc[0] + acc[1]) + (acc[2] + acc[3]);
            }
        }
    }
    fn forward<T: Copy + Default + core::ops::Mul<Output = T> + core::ops::Add<Output = T>>(
        x: &[T],
        ws: &[Vec<T>],
        bufs: &mut [Vec<T>; 3],
    ) {
        let [h1, h2, q] = bufs;
        layer(x, &ws[0], 4, 24, h1);
        layer(h1, &ws[1], 24, 48, h2);
        layer(h2, &ws[2], 48, 2, q);
    }
    let sizes = [4usize, 24, 48, 2];
    let ws64: Vec<Vec<f64>> = sizes
        .windows(2)
        .map(|w| (0..w[0] * w[1]).map(|i| (i as f64).sin()).collect())
        .collect();
    let ws32: Vec<Vec<f32>> = ws64
        .iter()
        .map(|w| w.iter().map(|&v| v as f32).collect())
        .collect();
    let x64: Vec<f64> = (0..BATCH * 4).map(|i| (i as f64 * 0.1).cos()).collect();
    let x32: Vec<f32> = x64.iter().map(|&v| v as f32).collect();
    let mut b64 = [Vec::new(), Vec::new(), Vec::new()];
    let mut b32 = [Vec::new(), Vec::new(), Vec::new()];
    c.bench_function("nn/forward_products_f64", |b| {
        b.iter(|| forward(black_box(&x64), &ws64, &mut b64))
    });
    c.bench_function("nn/forward_products_f32", |b| {
        b.iter(|| forward(black_box(&x32), &ws32, &mut b32))
    });
}

criterion_group!(benches, bench_update, bench_precision);
criterion_main!(benches);
