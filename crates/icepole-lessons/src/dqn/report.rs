//! What a worker training DQN tells the page, as plain data. For the lesson's run
//! ([`DqnReport`]): the episodes finished since its last report (their survival, epsilon, loss
//! and replay fill), the newest drawn episode, the network's weights now and then, the log and
//! the status line. For one of many seeds ([`SeedReport`]): the survival of its new episodes
//! and, at the end, how it ended. Every float goes bit for bit ([`Wire`]), so the page's copy
//! of the network acts exactly as the trainer's does.

use icepole::nn::{Linear, Matrix, Mlp};

use crate::jobs::wire::{Reader, Wire, WireError, Writer};

/// One report of the lesson's run.
#[derive(Debug, Clone, PartialEq)]
pub struct DqnReport {
    /// How many episodes the earlier reports carried: the index of `lengths[0]`.
    pub first_episode: usize,
    /// The survival (steps) of each episode finished since the last report.
    pub lengths: Vec<u32>,
    /// Epsilon at the start of each of those episodes.
    pub epsilons: Vec<f64>,
    /// The latest update's loss at each one's end (NaN before the first update).
    pub losses: Vec<f64>,
    /// The replay memory's length at each one's end.
    pub fills: Vec<f64>,
    /// A drawn episode that finished since the last report, if one did.
    pub drawn: Option<DrawnEpisode>,
    /// The weights now, when they are due (a few times a second, and at every pause and end).
    pub network: Option<NetworkWeights>,
    /// The lesson's printed lines so far: the trailing mean every 100 episodes, the verdict.
    pub log: Vec<String>,
    /// One line on the run: episode, epsilon, replay fill, loss, steps, trailing mean.
    pub status: String,
    /// Environment steps taken so far.
    pub env_steps: u64,
    /// Whether the run is over: solved, out of episodes, or stopped by an error.
    pub finished: bool,
    /// Why training stopped early (a setting the core rejects, a NaN), if it did.
    pub error: Option<String>,
    /// Whether this report answers a pause: training stands still and `network` is the
    /// network as it is now.
    pub paused: bool,
}

/// One report of a seed's run among many.
#[derive(Debug, Clone, PartialEq)]
pub struct SeedReport {
    /// The run's seed.
    pub seed: u64,
    /// How many episodes the earlier reports carried: the index of `lengths[0]`.
    pub first_episode: usize,
    /// The survival (steps) of each episode finished since the last report.
    pub lengths: Vec<u32>,
    /// How the run ended, in its last report.
    pub end: Option<SeedEnd>,
}

/// How a seed's run ended: what `icepole cartpole dqn --json` prints for it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum SeedEnd {
    /// Solved: the trailing mean reached the mark.
    Solved {
        /// The lesson's "solved after": the solving episode's index minus the window (100).
        after: usize,
        /// Episodes played.
        episodes: usize,
        /// Environment steps taken.
        env_steps: u64,
    },
    /// Out of episodes without solving.
    Unsolved {
        /// Episodes played.
        episodes: usize,
        /// Environment steps taken.
        env_steps: u64,
    },
    /// Stopped by an error (a NaN in the network, say).
    Failed {
        /// The error, in words.
        why: String,
    },
}

/// An episode kept for the replay on the canvas.
#[derive(Debug, Clone, PartialEq)]
pub struct DrawnEpisode {
    /// The episode's index.
    pub episode: usize,
    /// Its states, one per step, the first one first.
    pub states: Vec<[f64; 4]>,
}

/// A network's weights, layer by layer, exactly.
#[derive(Debug, Clone, PartialEq)]
pub struct NetworkWeights {
    /// Each layer, the first one first.
    pub layers: Vec<LayerWeights>,
}

/// One layer's weights.
#[derive(Debug, Clone, PartialEq)]
pub struct LayerWeights {
    /// Inputs of the layer.
    pub inputs: usize,
    /// Outputs of the layer.
    pub outputs: usize,
    /// The weight matrix, `outputs` rows of `inputs`, row by row.
    pub weight: Vec<f64>,
    /// The bias, one per output.
    pub bias: Vec<f64>,
}

impl NetworkWeights {
    /// The weights of `net`.
    pub fn of(net: &Mlp) -> NetworkWeights {
        NetworkWeights {
            layers: net
                .layers()
                .iter()
                .map(|l| LayerWeights {
                    inputs: l.inputs(),
                    outputs: l.outputs(),
                    weight: l.weight().as_slice().to_vec(),
                    bias: l.bias().as_slice().to_vec(),
                })
                .collect(),
        }
    }

    /// The network these weights make; shapes that do not fit together are an error.
    pub fn to_mlp(&self) -> Result<Mlp, String> {
        let mut layers = Vec::with_capacity(self.layers.len());
        for l in &self.layers {
            let weight = Matrix::from_vec(l.outputs, l.inputs, l.weight.clone());
            let bias = Matrix::from_vec(1, l.outputs, l.bias.clone());
            let layer = weight.and_then(|w| Linear::from_parts(w, bias?));
            layers.push(layer.map_err(|e| e.to_string())?);
        }
        Mlp::from_layers(layers).map_err(|e| e.to_string())
    }
}

impl Wire for DqnReport {
    fn put(&self, w: &mut Writer) {
        w.usize(self.first_episode);
        w.u32s(&self.lengths);
        w.f64s(&self.epsilons);
        w.f64s(&self.losses);
        w.f64s(&self.fills);
        w.option(self.drawn.as_ref(), |w, d| {
            w.usize(d.episode);
            w.states(&d.states);
        });
        w.option(self.network.as_ref(), |w, n| n.put(w));
        w.strs(&self.log);
        w.str(&self.status);
        w.u64(self.env_steps);
        w.bool(self.finished);
        w.option(self.error.as_ref(), |w, e| w.str(e));
        w.bool(self.paused);
    }

    fn take(r: &mut Reader<'_>) -> Result<Self, WireError> {
        Ok(DqnReport {
            first_episode: r.usize()?,
            lengths: r.u32s()?,
            epsilons: r.f64s()?,
            losses: r.f64s()?,
            fills: r.f64s()?,
            drawn: r.option(|r| {
                Ok(DrawnEpisode {
                    episode: r.usize()?,
                    states: r.states()?,
                })
            })?,
            network: r.option(NetworkWeights::take)?,
            log: r.strings()?,
            status: r.string()?,
            env_steps: r.u64()?,
            finished: r.bool()?,
            error: r.option(|r| r.string())?,
            paused: r.bool()?,
        })
    }
}

impl Wire for NetworkWeights {
    fn put(&self, w: &mut Writer) {
        w.list(&self.layers, |w, l| {
            w.usize(l.inputs);
            w.usize(l.outputs);
            w.f64s(&l.weight);
            w.f64s(&l.bias);
        });
    }

    fn take(r: &mut Reader<'_>) -> Result<Self, WireError> {
        let layers = r.list(24, |r| {
            Ok(LayerWeights {
                inputs: r.usize()?,
                outputs: r.usize()?,
                weight: r.f64s()?,
                bias: r.f64s()?,
            })
        })?;
        Ok(NetworkWeights { layers })
    }
}

impl Wire for SeedReport {
    fn put(&self, w: &mut Writer) {
        w.u64(self.seed);
        w.usize(self.first_episode);
        w.u32s(&self.lengths);
        w.option(self.end.as_ref(), |w, end| match end {
            SeedEnd::Solved {
                after,
                episodes,
                env_steps,
            } => {
                w.u8(0);
                w.usize(*after);
                w.usize(*episodes);
                w.u64(*env_steps);
            }
            SeedEnd::Unsolved {
                episodes,
                env_steps,
            } => {
                w.u8(1);
                w.usize(*episodes);
                w.u64(*env_steps);
            }
            SeedEnd::Failed { why } => {
                w.u8(2);
                w.str(why);
            }
        });
    }

    fn take(r: &mut Reader<'_>) -> Result<Self, WireError> {
        Ok(SeedReport {
            seed: r.u64()?,
            first_episode: r.usize()?,
            lengths: r.u32s()?,
            end: r.option(|r| match r.u8()? {
                0 => Ok(SeedEnd::Solved {
                    after: r.usize()?,
                    episodes: r.usize()?,
                    env_steps: r.u64()?,
                }),
                1 => Ok(SeedEnd::Unsolved {
                    episodes: r.usize()?,
                    env_steps: r.u64()?,
                }),
                2 => Ok(SeedEnd::Failed { why: r.string()? }),
                _ => Err(WireError),
            })?,
        })
    }
}

#[cfg(test)]
mod tests {
    use icepole::rng::Pcg64;
    use rand_core::SeedableRng;

    use super::*;

    #[test]
    fn weights_rebuild_the_same_network_bit_for_bit_through_bytes() {
        let net = Mlp::new(&[4, 24, 48, 2], &mut Pcg64::seed_from_u64(3)).unwrap();
        let bytes = NetworkWeights::of(&net).to_bytes();
        let back = NetworkWeights::from_bytes(&bytes).unwrap();
        let rebuilt = back.to_mlp().unwrap();
        assert_eq!(rebuilt.sizes(), net.sizes());
        for (a, b) in rebuilt.layers().iter().zip(net.layers()) {
            let bits = |m: &Matrix| m.as_slice().iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(a.weight()), bits(b.weight()));
            assert_eq!(bits(a.bias()), bits(b.bias()));
        }
    }

    #[test]
    fn weights_that_do_not_chain_are_an_error_not_a_panic() {
        let net = Mlp::new(&[4, 3, 2], &mut Pcg64::seed_from_u64(0)).unwrap();
        let mut w = NetworkWeights::of(&net);
        w.layers[1].inputs = 5;
        assert!(w.to_mlp().is_err());
        w.layers[1].inputs = 3;
        w.layers[0].bias.pop();
        assert!(w.to_mlp().is_err());
        assert!(NetworkWeights { layers: vec![] }.to_mlp().is_err());
    }

    #[test]
    fn reports_with_a_nan_loss_a_drawn_episode_and_every_end_round_trip() {
        let report = DqnReport {
            first_episode: 7,
            lengths: vec![12, 200],
            epsilons: vec![1.0, 0.93],
            losses: vec![f64::NAN, 0.25],
            fills: vec![12.0, 212.0],
            drawn: Some(DrawnEpisode {
                episode: 8,
                states: vec![[0.01, -0.02, 0.03, 0.1 + 0.2]],
            }),
            network: Some(NetworkWeights::of(
                &Mlp::new(&[4, 3, 2], &mut Pcg64::seed_from_u64(1)).unwrap(),
            )),
            log: vec![
                "[Episode 0] - Mean survival time over last 100 episodes was 12.0 ticks.".into(),
            ],
            status: "Episode 9".into(),
            env_steps: 212,
            finished: false,
            error: Some("Training stopped: NaN.".into()),
            paused: true,
        };
        let bytes = report.to_bytes();
        let back = DqnReport::from_bytes(&bytes).unwrap();
        assert!(back.losses[0].is_nan());
        assert_eq!(back.losses[1], 0.25);
        assert_eq!(
            DqnReport {
                losses: vec![],
                ..back
            },
            DqnReport {
                losses: vec![],
                ..report
            }
        );
        assert!(
            DqnReport::from_bytes(&bytes[..bytes.len() - 1]).is_err(),
            "cut short"
        );
        for end in [
            None,
            Some(SeedEnd::Solved {
                after: 74,
                episodes: 175,
                env_steps: 21_787,
            }),
            Some(SeedEnd::Unsolved {
                episodes: 1000,
                env_steps: 100_701,
            }),
            Some(SeedEnd::Failed {
                why: "Training stopped: a NaN.".into(),
            }),
        ] {
            let r = SeedReport {
                seed: u64::MAX,
                first_episode: 3,
                lengths: vec![9, 200],
                end,
            };
            assert_eq!(SeedReport::from_bytes(&r.to_bytes()), Ok(r));
        }
    }
}
