//! The DQN lesson's run as a worker runs it: a [`DqnSession`] worked a few environment steps
//! at a time for a slice of time, and after each slice a [`DqnReport`] of what changed since
//! the last one. The weights (1418 numbers for the lesson's network) go only a few times a
//! second, and at every pause and at the end, so the page's copy acts as the trained network
//! whenever training stands still.

use super::params::{Overrides, Recipe};
use super::report::{DqnReport, DrawnEpisode, NetworkWeights};
use super::session::DqnSession;
use crate::animation::{Throttle, run_for};

/// Environment steps per call; the clock is read between calls.
const STEPS_PER_CALL: u32 = 4;
/// The weights go at most this often while training (ms).
pub const WEIGHTS_EVERY_MS: f64 = 200.0;

/// The lesson's run and what its reports have carried so far.
pub struct DqnLessonJob {
    session: DqnSession,
    episodes_sent: usize,
    drawn_sent: Option<usize>,
    weights: Throttle,
}

impl DqnLessonJob {
    /// The run of `recipe` with `overrides` from `seed`, drawing every `draw_every`th
    /// episode; an invalid setting is an error that names it.
    pub fn new(
        recipe: Recipe,
        overrides: &Overrides,
        seed: u64,
        draw_every: u32,
    ) -> Result<Self, String> {
        Ok(DqnLessonJob {
            session: DqnSession::new(recipe, overrides, seed, draw_every)?,
            episodes_sent: 0,
            drawn_sent: None,
            weights: Throttle::new(WEIGHTS_EVERY_MS),
        })
    }

    /// Draws every `n`th episode from the next one on.
    pub fn set_draw_every(&mut self, n: u32) {
        self.session.set_draw_every(n);
    }

    /// Whether the run is over.
    pub fn is_finished(&self) -> bool {
        self.session.finished()
    }

    /// Trains for `budget_ms` by the clock `now` (ms), then reports.
    pub fn run_for(&mut self, budget_ms: f64, now: impl Fn() -> f64) -> DqnReport {
        let session = &mut self.session;
        run_for(budget_ms, &now, || session.advance(STEPS_PER_CALL));
        self.report(now(), false)
    }

    /// What changed since the last report, at time `now_ms`; the weights when they are due,
    /// when the run is over, or when `with_weights` asks for them (a pause).
    pub fn report(&mut self, now_ms: f64, with_weights: bool) -> DqnReport {
        let s = &self.session;
        let from = self.episodes_sent.min(s.episodes_done());
        let drawn = s
            .last_drawn_episode()
            .filter(|(e, _)| Some(*e) != self.drawn_sent)
            .map(|(episode, states)| DrawnEpisode {
                episode,
                states: states.to_vec(),
            });
        let weights_due = self.weights.take(now_ms, with_weights || s.finished());
        let report = DqnReport {
            first_episode: from,
            lengths: s.lengths()[from..].to_vec(),
            epsilons: s.epsilons()[from..].to_vec(),
            losses: s.losses()[from..].to_vec(),
            fills: s.replay_fills()[from..].to_vec(),
            network: weights_due.then(|| NetworkWeights::of(s.network())),
            log: s.log(),
            status: s.status_line(),
            env_steps: s.env_steps(),
            finished: s.finished(),
            error: s.error().map(str::to_string),
            paused: with_weights,
            drawn,
        };
        self.episodes_sent = s.episodes_done();
        if let Some(d) = &report.drawn {
            self.drawn_sent = Some(d.episode);
        }
        report
    }
}

#[cfg(test)]
mod tests {
    use core::cell::Cell;

    use icepole::agents::dqn::DqnTrainer;
    use icepole::rng::Pcg64;
    use rand_core::SeedableRng;

    use super::*;

    #[test]
    fn the_reports_pieced_together_are_the_whole_run_and_weights_come_when_due() {
        let mut job = DqnLessonJob::new(Recipe::Lesson, &Overrides::default(), 2, 3).unwrap();
        let t = Cell::new(0.0);
        // Each clock reading moves 0.5 ms on: a 5 ms slice is a few calls.
        let now = || {
            t.set(t.get() + 0.5);
            t.get()
        };
        let (mut lengths, mut weights, mut reports) = (Vec::new(), 0, 0);
        while lengths.len() < 40 {
            let r = job.run_for(5.0, now);
            assert_eq!(
                r.first_episode,
                lengths.len(),
                "no episode lost or repeated"
            );
            assert_eq!(r.lengths.len(), r.losses.len());
            lengths.extend(r.lengths);
            weights += usize::from(r.network.is_some());
            reports += 1;
        }
        assert!(
            weights * 10 < reports,
            "{weights} weights in {reports} reports"
        );
        let mut trainer =
            DqnTrainer::new(Recipe::Lesson.config(), Pcg64::seed_from_u64(2)).unwrap();
        while trainer.episode_lengths().len() < lengths.len() {
            trainer.step().unwrap();
        }
        assert_eq!(trainer.episode_lengths(), &lengths[..]);
        let paused = job.report(t.get(), true);
        assert!(paused.paused && paused.network.is_some() && paused.lengths.is_empty());
    }
}
