//! Experience replay: a fixed-capacity ring of transitions with uniform sampling.

use crate::rng::integers;
use alloc::vec::Vec;
use core::num::NonZeroU64;
use rand_core::Rng;

/// One step of experience.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transition {
    /// The observation the action was taken in.
    pub state: [f32; 4],
    /// The action's index.
    pub action: u8,
    /// The reward received.
    pub reward: f64,
    /// The observation after the step.
    pub next_state: [f32; 4],
    /// Whether the target must not bootstrap from `next_state` (a terminal state, or, in the
    /// lesson's recipe, any episode end).
    pub done: bool,
}

/// A ring buffer: the newest transition overwrites the oldest once `capacity` is reached. Its
/// memory is reserved up front, so pushing never allocates.
#[derive(Debug, Clone)]
pub struct ReplayBuffer<T> {
    items: Vec<T>,
    capacity: usize,
    next: usize,
}

impl<T: Copy> ReplayBuffer<T> {
    /// An empty buffer for `capacity` items (at least 1).
    pub fn new(capacity: usize) -> Self {
        let capacity = capacity.max(1);
        Self {
            items: Vec::with_capacity(capacity),
            capacity,
            next: 0,
        }
    }

    /// How many items are stored.
    pub fn len(&self) -> usize {
        self.items.len()
    }

    /// Whether nothing is stored yet.
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    /// The most items the buffer keeps.
    pub fn capacity(&self) -> usize {
        self.capacity
    }

    /// Stores `item`, evicting the oldest when full.
    pub fn push(&mut self, item: T) {
        if self.items.len() < self.capacity {
            self.items.push(item);
        } else {
            self.items[self.next] = item;
        }
        self.next = (self.next + 1) % self.capacity;
    }

    /// The item at storage slot `index` (slots are not in age order once the ring wraps).
    pub fn get(&self, index: usize) -> Option<&T> {
        self.items.get(index)
    }

    /// Fills `out` with `count` slot indices drawn uniformly with replacement. Nothing is drawn
    /// from an empty buffer.
    pub fn sample_with_replacement<R: Rng + ?Sized>(
        &self,
        count: usize,
        rng: &mut R,
        out: &mut Vec<usize>,
    ) {
        out.clear();
        if let Some(n) = NonZeroU64::new(self.items.len() as u64) {
            out.extend((0..count).map(|_| integers(rng, n) as usize));
        }
    }

    /// Fills `out` with `min(count, len)` distinct slot indices, uniformly (Floyd's algorithm:
    /// `count` draws, no allocation beyond `out`).
    pub fn sample_without_replacement<R: Rng + ?Sized>(
        &self,
        count: usize,
        rng: &mut R,
        out: &mut Vec<usize>,
    ) {
        out.clear();
        let n = self.items.len();
        let k = count.min(n);
        for j in n - k..n {
            // Uniform in 0..=j; `j + 1 >= 1`, so the bound is never zero.
            let t = integers(rng, NonZeroU64::MIN.saturating_add(j as u64)) as usize;
            let pick = if out.contains(&t) { j } else { t };
            out.push(pick);
        }
    }
}
