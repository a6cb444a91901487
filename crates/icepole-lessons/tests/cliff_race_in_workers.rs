//! The CliffWalking race handed to workers: each run's reports, as a worker slices them
//! (`run_to_end`), folded into the race give the race trained on the page's own thread, to the
//! bit, in any order; a failed run is reported and the others go on. (Here rather than beside
//! `cliff_walking::run_job`, which `jobs::job` imports: a test there that drives `jobs::job`
//! would make the two modules import each other.)

use icepole_lessons::cliff_walking::race::Race;
use icepole_lessons::cliff_walking::race_config::RaceConfig;
use icepole_lessons::cliff_walking::run_job::CliffRunJob;
use icepole_lessons::jobs::job::run_to_end;
use icepole_lessons::jobs::report::JobReport;
use icepole_lessons::settings::{Lesson, Settings};

/// The race in workers, each run's reports in slices, gives the race on this thread to
/// the bit, whatever order the runs finish in.
#[test]
fn runs_handed_to_workers_give_the_race_of_this_thread() {
    let s = Settings::default().switched_to(Lesson::CliffWalking);
    let config = RaceConfig::from_settings(&Settings {
        episodes: 80,
        seeds: 3,
        seed: 11,
        slippery: true,
        ..s
    });
    let mut here = Race::new(config);
    here.work(|| true);
    let mut there = Race::new(config);
    // Two episodes stepped here first: the workers' runs repeat them, and the tally skips them.
    there.step_episode();
    there.step_episode();
    let mut requests = Vec::new();
    while let Some(r) = there.next_request() {
        requests.push(r);
    }
    assert_eq!(requests.len(), 9);
    for (index, request) in requests.into_iter().rev() {
        for report in run_to_end(&request) {
            let JobReport::CliffRun(report) = report else {
                panic!("another kind of report: {report:?}");
            };
            there.apply(index, report).unwrap();
        }
    }
    assert!(there.is_finished());
    assert_eq!(there.tally(), here.tally());
    assert_eq!(there.progress(), 1.0);
}

#[test]
fn a_failed_run_is_reported_and_a_wrong_report_refused() {
    let s = Settings::default().switched_to(Lesson::CliffWalking);
    let config = RaceConfig::from_settings(&Settings {
        episodes: 20,
        seeds: 2,
        ..s
    });
    let mut race = Race::new(config);
    let (first, _) = race.next_request().unwrap();
    let (second, request) = race.next_request().unwrap();
    for report in run_to_end(&request) {
        let JobReport::CliffRun(report) = report else {
            panic!("another kind of report");
        };
        assert!(race.apply(first, report.clone()).is_err(), "not its run");
        race.apply(second, report).unwrap();
    }
    race.fail(first, "The worker stopped: out of memory.".into());
    assert_eq!(race.failures().len(), 1);
    while let Some((index, request)) = race.next_request() {
        for report in run_to_end(&request) {
            if let JobReport::CliffRun(r) = report {
                race.apply(index, r).unwrap();
            }
        }
    }
    assert!(race.is_finished());
    assert_eq!(
        race.tally()
            .means(icepole::agents::TdAlgorithm::QLearning)
            .len(),
        20
    );
    let bad = RaceConfig {
        alpha: 0.0,
        ..config
    };
    assert!(CliffRunJob::new(&bad, config.specs()[0]).is_err());
}
