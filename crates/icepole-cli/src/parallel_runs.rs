//! Independent runs spread over the machine's cores, reported in run order.
//!
//! Each run of `--runs R` depends on its seed alone, so the runs can go side by side. What they
//! report is passed on in run order: live for the earliest unfinished run, held back for the
//! later ones. The output is therefore exactly what running them one after another prints.

use std::collections::{BTreeMap, VecDeque};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::mpsc::{self, Sender};
use std::thread;

/// What a run reports as it goes.
pub enum Report<T> {
    /// A line of progress.
    Line(String),
    /// The run's result; nothing of this run follows it.
    Done(T),
}

/// What a run gets from [`in_run_order`]: a way to report progress and to learn that its result
/// is no longer wanted.
pub struct RunContext<'a, T, E> {
    run: u64,
    reports: Sender<(u64, Result<Report<T>, E>)>,
    stop: &'a AtomicBool,
}

impl<T, E> RunContext<'_, T, E> {
    /// Reports a line of progress.
    pub fn line(&self, text: String) {
        // The receiver only hangs up once it has stopped caring about every run.
        let _ = self.reports.send((self.run, Ok(Report::Line(text))));
    }

    /// Whether the result is no longer wanted (an earlier run failed, or the output closed), so
    /// that the run can give up early.
    pub fn is_stopped(&self) -> bool {
        self.stop.load(Ordering::Relaxed)
    }
}

/// Runs `run(i, context)` for i in 0..count, on as many threads as the machine has cores, and
/// hands every report to `sink` in the order of i: all of run 0's reports, then run 1's, and so
/// on. The first error (from a run or from `sink`), in that order, stops the other runs and is
/// returned after every report before it.
pub fn in_run_order<T: Send, E: Send>(
    count: u64,
    run: impl Fn(u64, &RunContext<'_, T, E>) -> Result<T, E> + Sync,
    mut sink: impl FnMut(Report<T>) -> Result<(), E>,
) -> Result<(), E> {
    let cores = thread::available_parallelism().map_or(1, |n| n.get());
    let threads = count.min(cores as u64);
    let next = AtomicU64::new(0);
    let stop = AtomicBool::new(false);
    let (reports, received) = mpsc::channel();
    thread::scope(|scope| {
        for _ in 0..threads {
            let (reports, next, stop, run) = (reports.clone(), &next, &stop, &run);
            scope.spawn(move || {
                while !stop.load(Ordering::Relaxed) {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    if i >= count {
                        break;
                    }
                    let context = RunContext {
                        run: i,
                        reports: reports.clone(),
                        stop,
                    };
                    let result = run(i, &context);
                    let _ = reports.send((i, result.map(Report::Done)));
                }
            });
        }
        // Only the workers' senders are left, so the loop below ends when the last one does.
        drop(reports);
        let mut held: BTreeMap<u64, VecDeque<Result<Report<T>, E>>> = BTreeMap::new();
        let mut turn = 0;
        let mut outcome = Ok(());
        for (i, report) in received {
            if outcome.is_err() {
                continue;
            }
            held.entry(i).or_default().push_back(report);
            while let Some(report) = held.get_mut(&turn).and_then(VecDeque::pop_front) {
                let finished = matches!(report, Ok(Report::Done(_)));
                if let Err(error) = report.and_then(&mut sink) {
                    stop.store(true, Ordering::Relaxed);
                    outcome = Err(error);
                    break;
                }
                if finished {
                    held.remove(&turn);
                    turn += 1;
                }
            }
        }
        outcome
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Run i reports "i.0", "i.1", ... and then i, the later runs faster than the earlier ones.
    fn reported(count: u64, fail_at: Option<u64>) -> (Vec<String>, Result<(), String>) {
        let mut seen = Vec::new();
        let result = in_run_order(
            count,
            |i, context: &RunContext<'_, u64, String>| {
                for step in 0..3 {
                    thread::sleep(std::time::Duration::from_millis(3 * (count - i)));
                    context.line(format!("{i}.{step}"));
                }
                if Some(i) == fail_at {
                    return Err(format!("run {i} failed"));
                }
                Ok(i)
            },
            |report| {
                seen.push(match report {
                    Report::Line(text) => text,
                    Report::Done(i) => format!("done {i}"),
                });
                Ok(())
            },
        );
        (seen, result)
    }

    #[test]
    fn reports_come_in_run_order() {
        let (seen, result) = reported(5, None);
        assert_eq!(result, Ok(()));
        let expected: Vec<String> = (0..5)
            .flat_map(|i| {
                let lines = (0..3).map(move |step| format!("{i}.{step}"));
                lines.chain([format!("done {i}")])
            })
            .collect();
        assert_eq!(seen, expected);
    }

    #[test]
    fn the_first_failure_in_run_order_ends_the_output() {
        let (seen, result) = reported(6, Some(2));
        assert_eq!(result, Err("run 2 failed".to_owned()));
        assert_eq!(seen.last().map(String::as_str), Some("2.2"));
        assert_eq!(seen.iter().filter(|s| s.starts_with("done")).count(), 2);
    }
}
