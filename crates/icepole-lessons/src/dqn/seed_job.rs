//! One seed's DQN run among many, as a worker runs it: the core's trainer on the recipe (with
//! the learner's overrides), advanced for a slice of time, and after each slice a
//! [`SeedReport`] of the episodes finished since the last. Nothing else is recorded, so the
//! run costs what `icepole cartpole dqn --recipe R --seed S --json` costs, and ends the same.

use icepole::agents::dqn::DqnTrainer;
use icepole::rng::Pcg64;
use rand_core::SeedableRng;

use super::params::{Overrides, Recipe};
use super::report::{SeedEnd, SeedReport};
use crate::animation::run_for;

/// Environment steps per call; the clock is read between calls.
const STEPS_PER_CALL: usize = 16;

/// A seed's run and what its reports have carried so far.
pub struct DqnSeedJob {
    trainer: DqnTrainer<Pcg64>,
    seed: u64,
    episodes_sent: usize,
    end: Option<SeedEnd>,
}

impl DqnSeedJob {
    /// The run of `recipe` with `overrides` from `seed`; a setting the core rejects is an
    /// error that names it.
    pub fn new(recipe: Recipe, overrides: &Overrides, seed: u64) -> Result<Self, String> {
        let trainer = DqnTrainer::new(overrides.apply_to(recipe), Pcg64::seed_from_u64(seed))
            .map_err(|e| format!("Cannot train with these settings: {e}."))?;
        Ok(DqnSeedJob {
            trainer,
            seed,
            episodes_sent: 0,
            end: None,
        })
    }

    /// Whether the run is over.
    pub fn is_finished(&self) -> bool {
        self.end.is_some()
    }

    /// Trains for `budget_ms` by the clock `now` (ms), then reports.
    pub fn run_for(&mut self, budget_ms: f64, now: impl Fn() -> f64) -> SeedReport {
        let (trainer, end) = (&mut self.trainer, &mut self.end);
        run_for(budget_ms, now, || {
            if end.is_some() {
                return false;
            }
            match trainer.advance(STEPS_PER_CALL) {
                Err(e) => {
                    *end = Some(SeedEnd::Failed {
                        why: format!("Training stopped: {e}."),
                    })
                }
                Ok(_) if trainer.is_finished() => {
                    let outcome = trainer.outcome();
                    *end = Some(match outcome.solved_after {
                        Some(after) => SeedEnd::Solved {
                            after,
                            episodes: outcome.episodes_run,
                            env_steps: outcome.env_steps,
                        },
                        None => SeedEnd::Unsolved {
                            episodes: outcome.episodes_run,
                            env_steps: outcome.env_steps,
                        },
                    })
                }
                Ok(_) => {}
            }
            end.is_none()
        });
        self.report()
    }

    /// The episodes finished since the last report, and the end once there is one.
    pub fn report(&mut self) -> SeedReport {
        let lengths = self.trainer.episode_lengths();
        let from = self.episodes_sent.min(lengths.len());
        self.episodes_sent = lengths.len();
        SeedReport {
            seed: self.seed,
            first_episode: from,
            lengths: lengths[from..].to_vec(),
            end: self.end.clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dqn::params::DqnParam;

    fn to_the_end(mut job: DqnSeedJob) -> (Vec<u32>, SeedEnd) {
        let mut lengths = Vec::new();
        let t = core::cell::Cell::new(0.0);
        let now = || {
            t.set(t.get() + 1.0);
            t.get()
        };
        loop {
            let r = job.run_for(40.0, now);
            assert_eq!(r.first_episode, lengths.len());
            lengths.extend(r.lengths);
            if let Some(end) = r.end {
                return (lengths, end);
            }
        }
    }

    #[test]
    fn a_seed_ends_as_the_trainer_run_in_one_go_ends() {
        // The lesson's recipe trains once per episode: a whole run is milliseconds.
        for seed in [0, 3] {
            let job = DqnSeedJob::new(Recipe::Lesson, &Overrides::default(), seed).unwrap();
            let (lengths, end) = to_the_end(job);
            let mut trainer =
                DqnTrainer::new(Recipe::Lesson.config(), Pcg64::seed_from_u64(seed)).unwrap();
            let outcome = trainer.run().unwrap();
            assert_eq!(lengths, trainer.episode_lengths());
            let expected = match outcome.solved_after {
                Some(after) => SeedEnd::Solved {
                    after,
                    episodes: outcome.episodes_run,
                    env_steps: outcome.env_steps,
                },
                None => SeedEnd::Unsolved {
                    episodes: outcome.episodes_run,
                    env_steps: outcome.env_steps,
                },
            };
            assert_eq!(end, expected, "seed {seed}");
        }
    }

    #[test]
    fn a_rejected_setting_is_an_error_before_anything_runs() {
        let mut o = Overrides::default();
        o.set(DqnParam::ReplayCapacity, 10.0);
        let err = DqnSeedJob::new(Recipe::Improved, &o, 0).err().unwrap();
        assert!(err.contains("learning_starts"), "{err}");
    }
}
