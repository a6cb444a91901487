//! A race's runs as they go between the page and a worker: the race's settings and the run
//! to start ([`RaceConfig`], [`RunSpec`]) one way, the run's reports ([`RunReport`]) the
//! other, every float bit for bit ([`Wire`]), so the page's tally is the one it would have
//! made itself.

use icepole::agents::TdAlgorithm;

use super::race_config::{RaceConfig, RunSpec};
use super::run::RunReport;
use crate::jobs::wire::{Reader, Wire, WireError, Writer};

impl Wire for RaceConfig {
    fn put(&self, w: &mut Writer) {
        w.f64(self.alpha);
        w.f64(self.gamma);
        w.f64(self.epsilon);
        w.usize(self.episodes);
        w.bool(self.slippery);
        w.u64(self.first_seed);
        w.usize(self.seeds);
    }

    fn take(r: &mut Reader<'_>) -> Result<Self, WireError> {
        Ok(RaceConfig {
            alpha: r.f64()?,
            gamma: r.f64()?,
            epsilon: r.f64()?,
            episodes: r.usize()?,
            slippery: r.bool()?,
            first_seed: r.u64()?,
            seeds: r.usize()?,
        })
    }
}

impl Wire for RunSpec {
    fn put(&self, w: &mut Writer) {
        w.u8(super::race_config::agent_index(self.algorithm) as u8);
        w.usize(self.seed_index);
        w.u64(self.seed);
    }

    fn take(r: &mut Reader<'_>) -> Result<Self, WireError> {
        Ok(RunSpec {
            algorithm: *TdAlgorithm::ALL
                .get(usize::from(r.u8()?))
                .ok_or(WireError)?,
            seed_index: r.usize()?,
            seed: r.u64()?,
        })
    }
}

impl Wire for RunReport {
    fn put(&self, w: &mut Writer) {
        self.spec.put(w);
        w.usize(self.first_episode);
        w.f64s(&self.reward_sums);
        // CliffWalking has four actions: a byte each.
        w.list(&self.policy, |w, &a| w.u8(a as u8));
        w.bool(self.finished);
    }

    fn take(r: &mut Reader<'_>) -> Result<Self, WireError> {
        Ok(RunReport {
            spec: RunSpec::take(r)?,
            first_episode: r.usize()?,
            reward_sums: r.f64s()?,
            policy: r.list(1, |r| r.u8().map(usize::from))?,
            finished: r.bool()?,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::settings::{Lesson, Settings};

    #[test]
    fn settings_runs_and_reports_round_trip_exactly() {
        let s = Settings::default().switched_to(Lesson::CliffWalking);
        let config = RaceConfig {
            alpha: 1.0 / 3.0,
            first_seed: u64::MAX,
            ..RaceConfig::from_settings(&s)
        };
        assert_eq!(RaceConfig::from_bytes(&config.to_bytes()), Ok(config));
        for spec in config.specs() {
            assert_eq!(RunSpec::from_bytes(&spec.to_bytes()), Ok(spec));
        }
        let report = RunReport {
            spec: config.specs()[2],
            first_episode: 7,
            reward_sums: vec![-13.0, -0.1 - 0.2, -100.0],
            policy: (0..48).map(|i| i % 4).collect(),
            finished: true,
        };
        assert_eq!(RunReport::from_bytes(&report.to_bytes()), Ok(report));
        assert!(RunSpec::from_bytes(&[3, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]).is_err());
    }
}
