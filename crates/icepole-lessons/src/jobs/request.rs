//! What the page sends a worker: a run to start ([`JobRequest`]), and what to do with the one
//! under way ([`ToWorker`]), as bytes ([`Wire`]).

use super::wire::{Reader, Wire, WireError, Writer};
use crate::cliff_walking::{RaceConfig, RunSpec};
use crate::dqn::params::{DqnParam, Overrides, Recipe};
use crate::q_learning::remote::QRunSpec;

/// A run for a worker.
#[derive(Debug, Clone, PartialEq)]
pub enum JobRequest {
    /// The DQN lesson's run, with all the page draws beside it.
    DqnLesson {
        /// The recipe.
        recipe: Recipe,
        /// The learner's changes to it.
        overrides: Overrides,
        /// The seed of every random draw.
        seed: u64,
        /// Every this many episodes one is kept for the replay.
        draw_every: u32,
    },
    /// One seed of a recipe among many, to its end.
    DqnSeed {
        /// The recipe.
        recipe: Recipe,
        /// The learner's changes to it.
        overrides: Overrides,
        /// The seed.
        seed: u64,
    },
    /// Q-learning's fast mode: the learner's run from its seed to its last episode.
    QLearningFast {
        /// The run.
        run: QRunSpec,
    },
    /// One run of the slippery-versus-firm comparison.
    QLearningCompare {
        /// The run.
        run: QRunSpec,
    },
    /// One run of a CliffWalking race: an agent on a seed.
    CliffRun {
        /// The settings every run of the race shares.
        config: RaceConfig,
        /// The agent and the seed.
        spec: RunSpec,
    },
}

/// A message from the page to a worker.
#[derive(Debug, Clone, PartialEq)]
pub enum ToWorker {
    /// Starts a run (replacing any run under way).
    Start(JobRequest),
    /// Stops after the slice under way, answering with a report of where the run stands.
    Pause,
    /// Goes on after a pause.
    Resume,
    /// The DQN lesson's run keeps every this many episodes from the next one on.
    DrawEvery(u32),
}

fn put_recipe(w: &mut Writer, recipe: Recipe, overrides: &Overrides) {
    w.u8(Recipe::ALL.iter().position(|r| *r == recipe).unwrap_or(0) as u8);
    let set: Vec<(usize, f64)> = DqnParam::ALL
        .iter()
        .enumerate()
        .filter_map(|(i, p)| overrides.get(*p).map(|v| (i, v)))
        .collect();
    w.list(&set, |w, &(i, v)| {
        w.u8(i as u8);
        w.f64(v);
    });
}

fn take_recipe(r: &mut Reader<'_>) -> Result<(Recipe, Overrides), WireError> {
    let recipe = *Recipe::ALL.get(usize::from(r.u8()?)).ok_or(WireError)?;
    let mut overrides = Overrides::default();
    let pairs = r.list(9, |r| Ok((r.u8()?, r.f64()?)))?;
    for (i, v) in pairs {
        let param = DqnParam::ALL.get(usize::from(i)).ok_or(WireError)?;
        overrides.set(*param, v);
    }
    Ok((recipe, overrides))
}

impl Wire for JobRequest {
    fn put(&self, w: &mut Writer) {
        match self {
            JobRequest::DqnLesson {
                recipe,
                overrides,
                seed,
                draw_every,
            } => {
                w.u8(0);
                put_recipe(w, *recipe, overrides);
                w.u64(*seed);
                w.u32(*draw_every);
            }
            JobRequest::DqnSeed {
                recipe,
                overrides,
                seed,
            } => {
                w.u8(1);
                put_recipe(w, *recipe, overrides);
                w.u64(*seed);
            }
            JobRequest::QLearningFast { run } => {
                w.u8(2);
                run.put(w);
            }
            JobRequest::QLearningCompare { run } => {
                w.u8(3);
                run.put(w);
            }
            JobRequest::CliffRun { config, spec } => {
                w.u8(4);
                config.put(w);
                spec.put(w);
            }
        }
    }

    fn take(r: &mut Reader<'_>) -> Result<Self, WireError> {
        Ok(match r.u8()? {
            0 => {
                let (recipe, overrides) = take_recipe(r)?;
                JobRequest::DqnLesson {
                    recipe,
                    overrides,
                    seed: r.u64()?,
                    draw_every: r.u32()?,
                }
            }
            1 => {
                let (recipe, overrides) = take_recipe(r)?;
                JobRequest::DqnSeed {
                    recipe,
                    overrides,
                    seed: r.u64()?,
                }
            }
            2 => JobRequest::QLearningFast {
                run: QRunSpec::take(r)?,
            },
            3 => JobRequest::QLearningCompare {
                run: QRunSpec::take(r)?,
            },
            4 => JobRequest::CliffRun {
                config: RaceConfig::take(r)?,
                spec: RunSpec::take(r)?,
            },
            _ => return Err(WireError),
        })
    }
}

impl Wire for ToWorker {
    fn put(&self, w: &mut Writer) {
        match self {
            ToWorker::Start(request) => {
                w.u8(0);
                request.put(w);
            }
            ToWorker::Pause => w.u8(1),
            ToWorker::Resume => w.u8(2),
            ToWorker::DrawEvery(n) => {
                w.u8(3);
                w.u32(*n);
            }
        }
    }

    fn take(r: &mut Reader<'_>) -> Result<Self, WireError> {
        Ok(match r.u8()? {
            0 => ToWorker::Start(JobRequest::take(r)?),
            1 => ToWorker::Pause,
            2 => ToWorker::Resume,
            3 => ToWorker::DrawEvery(r.u32()?),
            _ => return Err(WireError),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_message_round_trips_with_its_overrides_exact() {
        let mut overrides = Overrides::default();
        overrides.set(DqnParam::LearningRate, 0.1 + 0.2);
        overrides.set(DqnParam::BatchSize, 32.0);
        overrides.set(DqnParam::Tau, 1.0 / 3.0);
        let spec = QRunSpec {
            map: "SFFF,FHFH,FFFH,HFFG".into(),
            slippery: true,
            seed: u64::MAX,
            alpha: 1.0 / 3.0,
            gamma: 0.95,
            episodes: 2000,
        };
        for message in [
            ToWorker::Start(JobRequest::DqnLesson {
                recipe: Recipe::Improved,
                overrides: overrides.clone(),
                seed: 5,
                draw_every: 10,
            }),
            ToWorker::Start(JobRequest::DqnSeed {
                recipe: Recipe::Lesson,
                overrides,
                seed: 7,
            }),
            ToWorker::Start(JobRequest::QLearningFast { run: spec.clone() }),
            ToWorker::Start(JobRequest::QLearningCompare { run: spec }),
            ToWorker::Pause,
            ToWorker::Resume,
            ToWorker::DrawEvery(3),
        ] {
            assert_eq!(ToWorker::from_bytes(&message.to_bytes()), Ok(message));
        }
        assert!(ToWorker::from_bytes(&[9]).is_err());
        assert!(ToWorker::from_bytes(&[0, 0, 7]).is_err(), "no such recipe");
        assert!(ToWorker::from_bytes(&[1, 1]).is_err(), "one byte too many");
    }
}
