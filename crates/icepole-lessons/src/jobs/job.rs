//! The run a worker trains, whichever kind the page asked for, behind one interface: start it
//! from its request, run it for a slice of time, report where it stands.

use super::report::JobReport;
use super::request::JobRequest;
use crate::cliff_walking::run_job::CliffRunJob;
use crate::dqn::lesson_job::DqnLessonJob;
use crate::dqn::seed_job::DqnSeedJob;
use crate::q_learning::compare_job::CompareJob;
use crate::q_learning::fast_job::FastJob;

/// A run under way in a worker.
pub enum Job {
    /// The DQN lesson's run.
    DqnLesson(DqnLessonJob),
    /// One seed among many.
    DqnSeed(DqnSeedJob),
    /// Q-learning's fast mode.
    QLearningFast(FastJob),
    /// One run of the slippery-versus-firm comparison.
    QLearningCompare(CompareJob),
    /// One run of a CliffWalking race.
    CliffRun(CliffRunJob),
}

impl Job {
    /// The run `request` asks for, from its start; settings the core rejects are an error
    /// that says why.
    pub fn start(request: &JobRequest) -> Result<Job, String> {
        Ok(match request {
            JobRequest::DqnLesson {
                recipe,
                overrides,
                seed,
                draw_every,
            } => Job::DqnLesson(DqnLessonJob::new(*recipe, overrides, *seed, *draw_every)?),
            JobRequest::DqnSeed {
                recipe,
                overrides,
                seed,
            } => Job::DqnSeed(DqnSeedJob::new(*recipe, overrides, *seed)?),
            JobRequest::QLearningFast { run } => Job::QLearningFast(FastJob::new(run)?),
            JobRequest::QLearningCompare { run } => Job::QLearningCompare(CompareJob::new(run)?),
            JobRequest::CliffRun { config, spec } => {
                Job::CliffRun(CliffRunJob::new(config, *spec)?)
            }
        })
    }

    /// Trains for `budget_ms` by the clock `now` (ms), then reports.
    pub fn run_for(&mut self, budget_ms: f64, now: impl Fn() -> f64) -> JobReport {
        match self {
            Job::DqnLesson(j) => JobReport::Dqn(j.run_for(budget_ms, now)),
            Job::DqnSeed(j) => JobReport::DqnSeed(j.run_for(budget_ms, now)),
            Job::QLearningFast(j) => JobReport::QLearningFast(j.run_for(budget_ms, now)),
            Job::QLearningCompare(j) => JobReport::QLearningCompare(j.run_for(budget_ms, now)),
            Job::CliffRun(j) => JobReport::CliffRun(j.run_for(budget_ms, now)),
        }
    }

    /// Where the run stands, everything the page needs to show it standing still included
    /// (the network, the table), at time `now_ms`.
    pub fn pause_report(&mut self, now_ms: f64) -> JobReport {
        match self {
            Job::DqnLesson(j) => JobReport::Dqn(j.report(now_ms, true)),
            Job::DqnSeed(j) => JobReport::DqnSeed(j.report()),
            Job::QLearningFast(j) => JobReport::QLearningFast(j.report(now_ms, true)),
            Job::QLearningCompare(j) => JobReport::QLearningCompare(j.report()),
            Job::CliffRun(j) => JobReport::CliffRun(j.report()),
        }
    }

    /// The DQN lesson's run keeps every `n`th episode from the next one on (other runs keep
    /// none).
    pub fn set_draw_every(&mut self, n: u32) {
        if let Job::DqnLesson(j) = self {
            j.set_draw_every(n);
        }
    }

    /// Whether the run is over.
    pub fn is_finished(&self) -> bool {
        match self {
            Job::DqnLesson(j) => j.is_finished(),
            Job::DqnSeed(j) => j.is_finished(),
            Job::QLearningFast(j) => j.is_finished(),
            Job::QLearningCompare(j) => j.is_finished(),
            Job::CliffRun(j) => j.is_finished(),
        }
    }
}

/// Every report of `request`'s run to its end, slices of 10 ms on a clock that moves 1 ms at
/// each reading: the run as a worker would report it, for native tests and tools.
pub fn run_to_end(request: &JobRequest) -> Vec<JobReport> {
    let mut job = match Job::start(request) {
        Ok(job) => job,
        Err(why) => return vec![JobReport::Rejected(why)],
    };
    let t = core::cell::Cell::new(0.0);
    let now = || {
        t.set(t.get() + 1.0);
        t.get()
    };
    let mut reports = Vec::new();
    loop {
        let report = job.run_for(10.0, now);
        let last = report.is_final();
        reports.push(report);
        if last {
            return reports;
        }
    }
}
