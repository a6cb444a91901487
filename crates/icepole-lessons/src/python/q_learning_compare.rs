//! The Q-learning lesson's comparison in Python: the lesson's run (the Q-learning script's
//! loop) for every seed of each side, slippery ice then firm, each printing its Rewards line,
//! then each side's sentence, the one under the page's chart.

use icepole::agents::{RewardsLine, bucket_goal_counts};
use icepole::env::frozen_lake::Map;

use super::frozen_lake::make_env;
use super::script::{Tag, float, quoted};
use super::seeds::Seeds;
use crate::jobs::job::run_to_end;
use crate::jobs::report::JobReport;
use crate::q_learning::compare::{Comparison, SIDE_NAMES, seeds_per_side};
use crate::q_learning::training::Training;
use crate::settings::Settings;

/// The seeds each side runs for `seeds` per side (clamped as the comparison clamps them).
fn seeds(settings: &Settings, seeds: u32) -> Seeds {
    Seeds {
        first: settings.seed,
        count: seeds_per_side(seeds),
    }
}

/// The values of the comparison's template (`python/q_learning_compare.py`) for `seeds` runs
/// per side on `map` with the settings' hyperparameters, from the settings' seed on.
pub fn values(map: &Map, settings: &Settings, seeds_per_side: u32) -> Vec<(&'static str, String)> {
    let seeds = seeds(settings, seeds_per_side);
    vec![
        ("MAP", map.to_string()),
        ("ALPHA", float(settings.alpha)),
        ("GAMMA", float(settings.gamma)),
        ("EPISODES", settings.episodes.to_string()),
        ("SEED_TEXT", seeds.text()),
        ("SEEDS", seeds.expression()),
        ("MAKE_SLIPPERY_ENV", make_env(map, true)),
        ("MAKE_FIRM_ENV", make_env(map, false)),
    ]
}

/// The download's name: `icepole-qlearning-compare-seeds-1-5.py`.
pub fn file_name(settings: &Settings, seeds_per_side: u32) -> String {
    let seeds = seeds(settings, seeds_per_side).text().replace(" to ", "-");
    format!("icepole-qlearning-compare-seeds-{seeds}.py")
}

/// What the comparison's script prints, from the page's own model: each run's Rewards line
/// from its [`Training`], then each side's sentence from a [`Comparison`] whose runs went
/// through the workers' job, as the page's do. `None` when the settings cannot be trained.
pub fn output(map: &Map, settings: &Settings, seeds_per_side: u32) -> Option<String> {
    let mut comparison = Comparison::new(map, settings, seeds_per_side);
    while let Some((index, request)) = comparison.next_request() {
        for report in run_to_end(&request) {
            match report {
                JobReport::QLearningCompare(r) => comparison.apply(index, r).ok()?,
                _ => return None,
            }
        }
    }
    let sides = comparison.sides();
    let mut out = String::new();
    for (side, (name, slippery)) in sides.iter().zip(SIDE_NAMES.into_iter().zip([true, false])) {
        for seed in seeds(settings, seeds_per_side).list() {
            let mut t = Training::new(map.clone(), slippery, seed, settings).ok()?;
            t.advance_while(4096, || true);
            let counts = bucket_goal_counts(t.run.returns(), 10);
            out.push_str(&format!("{name}, seed {seed}: {}\n", RewardsLine(&counts)));
        }
        out.push_str(&side.describe(name));
        out.push('\n');
    }
    Some(out)
}

/// The line the panel lights for `comparison` over runs of `episodes` episodes, and the
/// values it shows: once every run is over, the sides' means on the summary line; before, the
/// run the newest report was about on the line that trains it, with how far it is or, once it
/// is over, its goals in the last tenth. Nothing before the first report.
pub fn lit(comparison: &Comparison, episodes: u32) -> (Option<Tag>, Vec<(String, String)>) {
    if comparison.is_finished() && comparison.error().is_none() {
        let means = SIDE_NAMES
            .iter()
            .zip(comparison.sides())
            .filter_map(|(name, side)| {
                let mean = side.mean_last_tenth()?;
                Some((format!("mean for {name}"), format!("{mean:.1}")))
            })
            .collect();
        return (Some(Tag::Summary), means);
    }
    let Some(run) = comparison.latest() else {
        return (None, Vec::new());
    };
    let name = SIDE_NAMES[usize::from(!run.slippery)];
    let mut live = vec![
        ("name".to_string(), quoted(name)),
        ("seed".to_string(), run.seed.to_string()),
    ];
    live.push(match run.last_tenth {
        Some(goals) => ("goals in the last tenth".into(), goals.to_string()),
        None => {
            let done = (run.progress * f64::from(episodes)).round();
            ("episodes run".into(), format!("{done} of {episodes}"))
        }
    });
    (Some(Tag::Run), live)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::jobs::request::JobRequest;
    use crate::python::script::Script;
    use crate::python::templates::Q_LEARNING_COMPARE;

    fn settings() -> Settings {
        Settings {
            episodes: 200,
            seed: 3,
            ..Settings::default()
        }
    }

    #[test]
    fn the_script_names_the_settings_and_both_sides() {
        let script = Script::fill(
            &Q_LEARNING_COMPARE.source(),
            &values(&Map::four_by_four(), &settings(), 4),
        )
        .unwrap();
        let text = script.text();
        assert!(
            text.contains("ALPHA = 0.1\nGAMMA = 0.95\nEPISODES = 200\nSEEDS = range(3, 7)\n"),
            "{text}"
        );
        assert!(text.contains("seeds 3 to 6 on each side"));
        assert!(text.contains("is_slippery=True") && text.contains("is_slippery=False"));
        let run = script.line_of(Tag::Run).unwrap();
        assert!(script.lines[run].text.contains("train(env, seed)"));
        let summary = script.line_of(Tag::Summary).unwrap();
        assert!(
            script.lines[summary]
                .text
                .contains("goals in the last tenth")
        );
        assert_eq!(
            file_name(&settings(), 4),
            "icepole-qlearning-compare-seeds-3-6.py"
        );
    }

    #[test]
    fn the_output_has_a_rewards_line_per_run_and_the_pages_sentences() {
        let out = output(&Map::four_by_four(), &settings(), 2).unwrap();
        let lines: Vec<&str> = out.lines().collect();
        assert_eq!(lines.len(), 6, "{out}");
        assert!(
            lines[0].starts_with("Slippery ice, seed 3: Rewards: ["),
            "{out}"
        );
        assert!(
            lines[4].starts_with("Firm ice, seed 4: Rewards: ["),
            "{out}"
        );
        assert!(
            lines[2].starts_with("Slippery ice: 2 runs, on average "),
            "{out}"
        );
        assert!(
            lines[5].ends_with("goals in the last tenth of each run."),
            "{out}"
        );
    }

    #[test]
    fn the_panel_follows_the_newest_report_then_lights_the_means() {
        // Long enough that the first report comes before the run's end.
        let s = Settings {
            episodes: 3000,
            ..settings()
        };
        let mut c = Comparison::new(&Map::four_by_four(), &s, 1);
        assert_eq!(lit(&c, s.episodes), (None, Vec::new()));
        let requests: Vec<(usize, JobRequest)> = core::iter::from_fn(|| c.next_request()).collect();
        let (firm, request) = &requests[1];
        let reports = run_to_end(request);
        let JobReport::QLearningCompare(first) = reports[0].clone() else {
            panic!("{:?}", reports[0]);
        };
        c.apply(*firm, first).unwrap();
        let (tag, live) = lit(&c, s.episodes);
        assert_eq!(tag, Some(Tag::Run));
        assert_eq!(live[0], ("name".into(), "\"Firm ice\"".into()));
        assert_eq!(live[1], ("seed".into(), "3".into()));
        assert_eq!(live[2].0, "episodes run");
        for (index, request) in &requests {
            for report in run_to_end(request) {
                let JobReport::QLearningCompare(r) = report else {
                    panic!("{report:?}");
                };
                c.apply(*index, r).unwrap();
            }
        }
        let (tag, live) = lit(&c, s.episodes);
        assert_eq!(tag, Some(Tag::Summary));
        let names: Vec<&str> = live.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(names, ["mean for Slippery ice", "mean for Firm ice"]);
    }
}
