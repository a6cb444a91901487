//! The update that `benches/nn.rs` times natively and `web/tests/dqn_update_timing.rs` times in
//! the browser, in one file that both include, so that the two figures are of the same work.
//!
//! 16 batches of random states and moving targets, as in DQN, so that the gradients stay the
//! size they have in training. (Fitting one fixed batch for millions of steps instead drives
//! them towards subnormal numbers, a case training never reaches.)
// Each includer uses a different part of it.
#![allow(dead_code)]

use core::mem::take;
use icepole::nn::{Adam, AdamConfig, Matrix, Mlp, Tape, Var};
use icepole::rng::{Pcg64, random_f64};
use rand_core::SeedableRng;

/// Rows per batch.
pub const BATCH: usize = 64;
/// Distinct batches the updates cycle through.
pub const BATCHES: usize = 16;

/// One batch of states, regression targets and actions.
pub struct Batch {
    /// The states, BATCH x 4.
    pub x: Matrix,
    /// The regression targets, BATCH x 1.
    pub target: Matrix,
    /// The actions taken.
    pub actions: Vec<usize>,
}

/// A 4-24-48-2 network, its optimiser, the batches and a reusable tape.
pub struct UpdateWorkload {
    /// The network being trained.
    pub net: Mlp,
    adam: Adam,
    /// The batches, used in turn.
    pub batches: Vec<Batch>,
    next: usize,
    tape: Tape,
    params: Vec<Var>,
}

impl UpdateWorkload {
    /// The workload from seed 0: the network first, then the batches.
    pub fn new() -> Self {
        let mut rng = Pcg64::seed_from_u64(0);
        let net = Mlp::new(&[4, 24, 48, 2], &mut rng).unwrap();
        let mut uniform = |scale: f64| (random_f64(&mut rng) * 2.0 - 1.0) * scale;
        let batches = (0..BATCHES)
            .map(|_| Batch {
                x: Matrix::from_fn(BATCH, 4, |_, _| uniform(2.0)),
                target: Matrix::from_fn(BATCH, 1, |_, _| uniform(10.0)),
                actions: (0..BATCH)
                    .map(|_| usize::from(uniform(1.0) > 0.0))
                    .collect(),
            })
            .collect();
        Self {
            net,
            adam: Adam::new(AdamConfig::with_lr(1e-3)).unwrap(),
            batches,
            next: 0,
            tape: Tape::new(),
            params: Vec::new(),
        }
    }

    /// One update (forward, Huber loss on the taken actions, backward, Adam) on the next batch,
    /// reusing the workload's tape; returns the loss.
    pub fn update(&mut self) -> f64 {
        // Lent out for the call, so that one path does every update.
        let (mut tape, mut params) = (take(&mut self.tape), take(&mut self.params));
        let loss = self.update_on(&mut tape, &mut params);
        (self.tape, self.params) = (tape, params);
        loss
    }

    /// [`update`](Self::update) on a tape the caller passes.
    pub fn update_on(&mut self, tape: &mut Tape, params: &mut Vec<Var>) -> f64 {
        let batch = self.next_batch();
        update(
            &mut self.net,
            &mut self.adam,
            &self.batches[batch],
            tape,
            params,
        )
    }

    fn next_batch(&mut self) -> usize {
        let batch = self.next;
        self.next = (self.next + 1) % BATCHES;
        batch
    }
}

fn update(
    net: &mut Mlp,
    adam: &mut Adam,
    batch: &Batch,
    tape: &mut Tape,
    params: &mut Vec<Var>,
) -> f64 {
    tape.clear();
    let x = tape.constant(&batch.x);
    let q = net.record(tape, x, params).unwrap();
    let q_a = tape.gather(q, &batch.actions).unwrap();
    let y = tape.constant(&batch.target);
    let loss = tape.huber(q_a, y, 1.0).unwrap();
    let value = tape.value(loss).as_slice()[0];
    tape.backward(loss).unwrap();
    net.adam_step(adam, tape, params).unwrap();
    value
}
