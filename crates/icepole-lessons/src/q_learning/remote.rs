//! Q-learning runs that a worker trains for the page, as plain data: what run to train
//! ([`QRunSpec`]), what the fast mode reports as it goes ([`QRunReport`]), and what one run of
//! the slippery-versus-firm comparison reports ([`CompareReport`]). Every float goes bit for
//! bit ([`Wire`]): the page shows the worker's table as its own.

use icepole::agents::{QTable, QUpdate};
use icepole::env::frozen_lake::Map;

use super::training::Training;
use crate::jobs::wire::{Reader, Wire, WireError, Writer};
use crate::settings::Settings;

/// A Q-learning run on FrozenLake: the map, the ice, the seed and the learner's settings.
#[derive(Debug, Clone, PartialEq)]
pub struct QRunSpec {
    /// The map, rows separated by commas.
    pub map: String,
    /// Whether the ice is slippery.
    pub slippery: bool,
    /// The seed of every random draw.
    pub seed: u64,
    /// The learning rate.
    pub alpha: f64,
    /// The discount.
    pub gamma: f64,
    /// Episodes to train.
    pub episodes: u32,
}

impl QRunSpec {
    /// The run on `map` with `slippery` ice from `seed`, with the settings' alpha, gamma and
    /// episodes.
    pub fn of(map: &Map, slippery: bool, seed: u64, settings: &Settings) -> QRunSpec {
        QRunSpec {
            map: map.to_string(),
            slippery,
            seed,
            alpha: settings.alpha,
            gamma: settings.gamma,
            episodes: settings.episodes,
        }
    }

    /// The run itself, fresh; a map or a setting the core rejects is an error that says why.
    pub fn training(&self) -> Result<Training, String> {
        let map: Map = self
            .map
            .parse()
            .map_err(|e: icepole::env::frozen_lake::MapError| e.to_string())?;
        let settings = Settings {
            alpha: self.alpha,
            gamma: self.gamma,
            episodes: self.episodes,
            ..Settings::default()
        };
        Training::new(map, self.slippery, self.seed, &settings)
    }
}

/// The fast mode's report: the episodes finished since the last report, and the table and
/// the last update as they are now.
#[derive(Debug, Clone, PartialEq)]
pub struct QRunReport {
    /// How many episodes the earlier reports carried: the index of `returns[0]`.
    pub first_episode: usize,
    /// The discounted return of each episode finished since the last report.
    pub returns: Vec<f64>,
    /// The table now, when it is due (a few times a second, and at the end).
    pub q: Option<QValues>,
    /// The last update.
    pub last_update: Option<UpdateData>,
    /// The agent's state in the episode under way, if one is.
    pub agent: Option<usize>,
    /// Environment steps taken so far.
    pub env_steps: u64,
    /// Whether every episode has run.
    pub finished: bool,
}

/// A Q-table's values, state by state, exactly.
#[derive(Debug, Clone, PartialEq)]
pub struct QValues {
    /// Actions per state.
    pub actions: usize,
    /// The values, `actions` per state.
    pub values: Vec<f64>,
}

impl QValues {
    /// The values of `q`.
    pub fn of(q: &QTable) -> QValues {
        QValues {
            actions: q.n_actions(),
            values: q.values().to_vec(),
        }
    }

    /// The table they make.
    pub fn to_table(&self) -> QTable {
        let actions = self.actions.max(1);
        let states = self.values.len() / actions;
        let mut q = QTable::zeros(states, actions);
        for (state, row) in self.values.chunks_exact(actions).enumerate() {
            for (action, &v) in row.iter().enumerate() {
                q.set(state, action, v);
            }
        }
        q
    }
}

/// The core's [`QUpdate`] as plain data.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UpdateData {
    episode: usize,
    t: usize,
    state: usize,
    action: usize,
    next_state: usize,
    reward: f64,
    old_q: f64,
    max_next_q: f64,
    next_value: f64,
    next_action: Option<usize>,
    new_q: f64,
    terminated: bool,
    truncated: bool,
}

impl From<&QUpdate> for UpdateData {
    fn from(u: &QUpdate) -> Self {
        UpdateData {
            episode: u.episode,
            t: u.t,
            state: u.state,
            action: u.action,
            next_state: u.next_state,
            reward: u.reward,
            old_q: u.old_q,
            max_next_q: u.max_next_q,
            next_value: u.next_value,
            next_action: u.next_action,
            new_q: u.new_q,
            terminated: u.terminated,
            truncated: u.truncated,
        }
    }
}

impl From<UpdateData> for QUpdate {
    fn from(u: UpdateData) -> Self {
        QUpdate {
            episode: u.episode,
            t: u.t,
            state: u.state,
            action: u.action,
            next_state: u.next_state,
            reward: u.reward,
            old_q: u.old_q,
            max_next_q: u.max_next_q,
            next_value: u.next_value,
            next_action: u.next_action,
            new_q: u.new_q,
            terminated: u.terminated,
            truncated: u.truncated,
        }
    }
}

/// One comparison run's report: how far it is, and its result at the end.
#[derive(Debug, Clone, PartialEq)]
pub struct CompareReport {
    /// Whether the ice is slippery.
    pub slippery: bool,
    /// The run's seed.
    pub seed: u64,
    /// Finished episodes over all episodes, in `[0, 1]`.
    pub progress: f64,
    /// The result, once every episode has run.
    pub done: Option<CompareSummary>,
}

/// What the comparison keeps of a finished run.
#[derive(Debug, Clone, PartialEq)]
pub struct CompareSummary {
    /// The run's 50-episode moving average of the return.
    pub average: Vec<f64>,
    /// Goals in the last tenth of the run.
    pub last_tenth: usize,
    /// Value iteration's optimum for the run's lake and discount.
    pub optimum: Option<f64>,
}

impl Wire for QRunSpec {
    fn put(&self, w: &mut Writer) {
        w.str(&self.map);
        w.bool(self.slippery);
        w.u64(self.seed);
        w.f64(self.alpha);
        w.f64(self.gamma);
        w.u32(self.episodes);
    }

    fn take(r: &mut Reader<'_>) -> Result<Self, WireError> {
        Ok(QRunSpec {
            map: r.string()?,
            slippery: r.bool()?,
            seed: r.u64()?,
            alpha: r.f64()?,
            gamma: r.f64()?,
            episodes: r.u32()?,
        })
    }
}

impl Wire for QRunReport {
    fn put(&self, w: &mut Writer) {
        w.usize(self.first_episode);
        w.f64s(&self.returns);
        w.option(self.q.as_ref(), |w, q| {
            w.usize(q.actions);
            w.f64s(&q.values);
        });
        w.option(self.last_update.as_ref(), |w, u| u.put(w));
        w.option(self.agent.as_ref(), |w, a| w.usize(*a));
        w.u64(self.env_steps);
        w.bool(self.finished);
    }

    fn take(r: &mut Reader<'_>) -> Result<Self, WireError> {
        Ok(QRunReport {
            first_episode: r.usize()?,
            returns: r.f64s()?,
            q: r.option(|r| {
                Ok(QValues {
                    actions: r.usize()?,
                    values: r.f64s()?,
                })
            })?,
            last_update: r.option(UpdateData::take)?,
            agent: r.option(|r| r.usize())?,
            env_steps: r.u64()?,
            finished: r.bool()?,
        })
    }
}

impl Wire for UpdateData {
    fn put(&self, w: &mut Writer) {
        for n in [
            self.episode,
            self.t,
            self.state,
            self.action,
            self.next_state,
        ] {
            w.usize(n);
        }
        for x in [
            self.reward,
            self.old_q,
            self.max_next_q,
            self.next_value,
            self.new_q,
        ] {
            w.f64(x);
        }
        w.option(self.next_action.as_ref(), |w, a| w.usize(*a));
        w.bool(self.terminated);
        w.bool(self.truncated);
    }

    fn take(r: &mut Reader<'_>) -> Result<Self, WireError> {
        Ok(UpdateData {
            episode: r.usize()?,
            t: r.usize()?,
            state: r.usize()?,
            action: r.usize()?,
            next_state: r.usize()?,
            reward: r.f64()?,
            old_q: r.f64()?,
            max_next_q: r.f64()?,
            next_value: r.f64()?,
            new_q: r.f64()?,
            next_action: r.option(|r| r.usize())?,
            terminated: r.bool()?,
            truncated: r.bool()?,
        })
    }
}

impl Wire for CompareReport {
    fn put(&self, w: &mut Writer) {
        w.bool(self.slippery);
        w.u64(self.seed);
        w.f64(self.progress);
        w.option(self.done.as_ref(), |w, d| {
            w.f64s(&d.average);
            w.usize(d.last_tenth);
            w.option(d.optimum.as_ref(), |w, o| w.f64(*o));
        });
    }

    fn take(r: &mut Reader<'_>) -> Result<Self, WireError> {
        Ok(CompareReport {
            slippery: r.bool()?,
            seed: r.u64()?,
            progress: r.f64()?,
            done: r.option(|r| {
                Ok(CompareSummary {
                    average: r.f64s()?,
                    last_tenth: r.usize()?,
                    optimum: r.option(|r| r.f64())?,
                })
            })?,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_spec_builds_the_run_the_settings_build() {
        let s = Settings {
            alpha: 0.3,
            gamma: 0.9,
            episodes: 50,
            ..Settings::default()
        };
        let map = Map::four_by_four();
        let spec = QRunSpec::of(&map, true, 9, &s);
        let back = QRunSpec::from_bytes(&spec.to_bytes()).unwrap();
        assert_eq!(back, spec);
        let mut a = back.training().unwrap();
        let mut b = Training::new(map, true, 9, &s).unwrap();
        a.advance_while(64, || true);
        b.advance_while(64, || true);
        assert_eq!(a.run.returns(), b.run.returns());
        assert_eq!(a.run.q_table(), b.run.q_table());
        let bad = QRunSpec {
            map: "SFH".into(),
            ..spec
        };
        assert!(bad.training().is_err());
    }

    #[test]
    fn tables_and_updates_round_trip_exactly() {
        let s = Settings::default();
        let mut t = Training::new(Map::four_by_four(), true, 3, &s).unwrap();
        t.advance(500);
        let u = *t.run.last_update().unwrap();
        let report = QRunReport {
            first_episode: 4,
            returns: vec![0.0, 0.95f64.powi(5), f64::NAN],
            q: Some(QValues::of(t.run.q_table())),
            last_update: Some(UpdateData::from(&u)),
            agent: Some(3),
            env_steps: 500,
            finished: false,
        };
        let back = QRunReport::from_bytes(&report.to_bytes()).unwrap();
        assert_eq!(&back.q.as_ref().unwrap().to_table(), t.run.q_table());
        assert_eq!(QUpdate::from(back.last_update.unwrap()), u);
        assert!(back.returns[2].is_nan());
        assert_eq!(back.returns[..2], report.returns[..2]);
        let compare = CompareReport {
            slippery: false,
            seed: 2,
            progress: 1.0,
            done: Some(CompareSummary {
                average: vec![0.1 + 0.2],
                last_tenth: 190,
                optimum: Some(0.95f64.powi(5)),
            }),
        };
        assert_eq!(CompareReport::from_bytes(&compare.to_bytes()), Ok(compare));
    }
}
