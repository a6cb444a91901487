//! What a worker sends the page: that it is ready for messages, then its runs' reports, as
//! bytes ([`Wire`]).

use super::wire::{Reader, Wire, WireError, Writer};
use crate::cliff_walking::RunReport;
use crate::dqn::report::{DqnReport, SeedReport};
use crate::q_learning::remote::{CompareReport, QRunReport};

/// A report of the run under way.
#[derive(Debug, Clone, PartialEq)]
pub enum JobReport {
    /// The DQN lesson's run.
    Dqn(DqnReport),
    /// One seed among many.
    DqnSeed(SeedReport),
    /// Q-learning's fast mode.
    QLearningFast(QRunReport),
    /// One run of the slippery-versus-firm comparison.
    QLearningCompare(CompareReport),
    /// One run of a CliffWalking race.
    CliffRun(RunReport),
    /// The run could not start (a setting the core rejects), and why.
    Rejected(String),
}

impl JobReport {
    /// Whether this is the run's last report: it ended, or it never started.
    pub fn is_final(&self) -> bool {
        match self {
            JobReport::Dqn(r) => r.finished,
            JobReport::DqnSeed(r) => r.end.is_some(),
            JobReport::QLearningFast(r) => r.finished,
            JobReport::QLearningCompare(r) => r.done.is_some(),
            JobReport::CliffRun(r) => r.finished,
            JobReport::Rejected(_) => true,
        }
    }
}

/// A message from a worker to the page.
#[derive(Debug, Clone, PartialEq)]
pub enum FromWorker {
    /// The worker's code is loaded and it listens: messages sent before this would be lost.
    Ready,
    /// A report of the run under way (boxed: a report is large, and `Ready` is nothing).
    Report(Box<JobReport>),
}

impl Wire for FromWorker {
    fn put(&self, w: &mut Writer) {
        let FromWorker::Report(report) = self else {
            return w.u8(0);
        };
        match &**report {
            JobReport::Dqn(r) => {
                w.u8(1);
                r.put(w);
            }
            JobReport::DqnSeed(r) => {
                w.u8(2);
                r.put(w);
            }
            JobReport::QLearningFast(r) => {
                w.u8(3);
                r.put(w);
            }
            JobReport::QLearningCompare(r) => {
                w.u8(4);
                r.put(w);
            }
            JobReport::Rejected(why) => {
                w.u8(5);
                w.str(why);
            }
            JobReport::CliffRun(r) => {
                w.u8(6);
                r.put(w);
            }
        }
    }

    fn take(r: &mut Reader<'_>) -> Result<Self, WireError> {
        take_some::<true, true>(r)
    }
}

/// Reads a message from a worker, as [`Wire::from_bytes`] does; a page passes the one that
/// knows the reports of its lessons, so that a bundle holds no code for the others' reports.
pub type Decoder = fn(&[u8]) -> Result<FromWorker, WireError>;

/// The tabular lessons' [`Decoder`] (Q-learning's and CliffWalking's): a DQN report is an
/// error (the first bundle, which has no DQN lesson, then holds none of their code).
pub fn q_learning_message(bytes: &[u8]) -> Result<FromWorker, WireError> {
    decode::<true, false>(bytes)
}

/// The DQN lesson's [`Decoder`]: a Q-learning report is an error.
pub fn dqn_message(bytes: &[u8]) -> Result<FromWorker, WireError> {
    decode::<false, true>(bytes)
}

fn decode<const Q: bool, const DQN: bool>(bytes: &[u8]) -> Result<FromWorker, WireError> {
    let mut r = Reader::new(bytes);
    let message = take_some::<Q, DQN>(&mut r)?;
    r.end()?;
    Ok(message)
}

/// A message whose report, if any, is a tabular one, Q-learning's or CliffWalking's (when
/// `Q`), or a DQN one (when `DQN`).
fn take_some<const Q: bool, const DQN: bool>(r: &mut Reader<'_>) -> Result<FromWorker, WireError> {
    let report = match r.u8()? {
        0 => return Ok(FromWorker::Ready),
        1 if DQN => JobReport::Dqn(DqnReport::take(r)?),
        2 if DQN => JobReport::DqnSeed(SeedReport::take(r)?),
        3 if Q => JobReport::QLearningFast(QRunReport::take(r)?),
        4 if Q => JobReport::QLearningCompare(CompareReport::take(r)?),
        5 => JobReport::Rejected(r.string()?),
        6 if Q => JobReport::CliffRun(RunReport::take(r)?),
        _ => return Err(WireError),
    };
    Ok(FromWorker::Report(Box::new(report)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ready_and_every_kind_of_report_round_trip() {
        for message in [
            FromWorker::Ready,
            FromWorker::Report(Box::new(JobReport::Rejected("Cannot train.".into()))),
            FromWorker::Report(Box::new(JobReport::QLearningCompare(CompareReport {
                slippery: true,
                seed: 1,
                progress: 0.5,
                done: None,
            }))),
        ] {
            assert_eq!(FromWorker::from_bytes(&message.to_bytes()), Ok(message));
        }
        assert!(FromWorker::from_bytes(&[7]).is_err());
    }

    #[test]
    fn each_lessons_decoder_reads_its_own_reports_only() {
        let q = FromWorker::Report(Box::new(JobReport::QLearningCompare(CompareReport {
            slippery: false,
            seed: 3,
            progress: 1.0,
            done: None,
        })));
        let bytes = q.to_bytes();
        assert_eq!(q_learning_message(&bytes), Ok(q));
        assert!(dqn_message(&bytes).is_err());
        let ready = FromWorker::Ready.to_bytes();
        assert_eq!(dqn_message(&ready), Ok(FromWorker::Ready));
        let mut long = ready.clone();
        long.push(0);
        assert!(q_learning_message(&long).is_err(), "a byte too many");
    }
}
