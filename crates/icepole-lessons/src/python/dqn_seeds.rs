//! The DQN lesson's many seeds of each recipe in PyTorch: the one-run script's `train` for
//! every seed, with the lesson's recipe's settings and then the improved one's. The same in
//! law, not in bits, as that script; it says so.

use super::dqn::keywords;
use super::script::{Tag, quoted};
use super::seeds::Seeds;
use crate::dqn::params::{Overrides, Recipe};
use crate::dqn::report::SeedEnd;
use crate::dqn::seeds::{RunState, SeedRuns};

/// The values of the seeds' template (`python/dqn_seeds.py`) for `count` seeds of each
/// recipe from `first_seed` on, trained with the learner's `overrides`.
pub fn values(overrides: &Overrides, first_seed: u64, count: u64) -> Vec<(&'static str, String)> {
    let seeds = Seeds {
        first: first_seed,
        count,
    };
    vec![
        ("SEED_TEXT", seeds.text()),
        ("SEEDS", seeds.expression()),
        ("LESSON", keywords(&overrides.apply_to(Recipe::Lesson))),
        ("IMPROVED", keywords(&overrides.apply_to(Recipe::Improved))),
    ]
}

/// The download's name: `icepole-dqn-seeds-5-14.py`.
pub fn file_name(first_seed: u64, count: u64) -> String {
    let seeds = Seeds {
        first: first_seed,
        count,
    };
    format!("icepole-dqn-seeds-{}.py", seeds.text().replace(" to ", "-"))
}

/// The line the panel lights once a seed has landed, the run that trains it, with its recipe,
/// its seed and its "solved after" (`None` when it did not solve). Nothing before.
pub fn lit(runs: &SeedRuns) -> (Option<Tag>, Vec<(String, String)>) {
    let Some(run) = runs.landed() else {
        return (None, Vec::new());
    };
    let mut live = vec![
        ("name".to_string(), quoted(run.recipe.id())),
        ("seed".to_string(), run.seed.to_string()),
    ];
    live.push(match &run.state {
        RunState::Done(SeedEnd::Solved { after, .. }) => ("after".into(), after.to_string()),
        RunState::Done(SeedEnd::Failed { why }) => ("stopped".into(), why.clone()),
        _ => ("after".into(), "None".into()),
    });
    (Some(Tag::Run), live)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dqn::report::SeedReport;
    use crate::python::script::Script;
    use crate::python::templates::DQN_SEEDS;

    #[test]
    fn the_script_trains_every_seed_of_both_recipes_with_the_learners_settings() {
        let mut overrides = Overrides::default();
        overrides.set(crate::dqn::params::DqnParam::LearningRate, 0.002);
        let script = Script::fill(&DQN_SEEDS.source(), &values(&overrides, 5, 10)).unwrap();
        let text = script.text();
        assert!(text.contains("seeds 5 to 14.") && text.contains("SEEDS = range(5, 15)\n"));
        assert!(text.contains("same recipe in law, not in bits"));
        // Both recipes' tables hold their settings, the learner's rate in each.
        assert!(
            text.contains("    \"lesson\": dict(\n        HIDDEN=[24, 48],\n"),
            "{text}"
        );
        assert_eq!(
            text.matches("        LEARNING_RATE=0.002,\n").count(),
            2,
            "{text}"
        );
        assert!(text.contains("        TRAIN_EVERY=0,  # 0: one update after each episode"));
        // The one-run script's train(), taken in whole.
        assert!(text.contains("def train(seed, log):") && !text.contains("{{"));
        let run = script.line_of(Tag::Run).unwrap();
        assert!(script.lines[run].text.contains("train(seed, log="));
        assert_eq!(file_name(5, 10), "icepole-dqn-seeds-5-14.py");
    }

    #[test]
    fn the_panel_lights_the_seed_that_landed_last() {
        let mut runs = SeedRuns::new(3, 1, &Overrides::default()).unwrap();
        assert_eq!(lit(&runs), (None, Vec::new()));
        let (index, _) = runs.next_request().unwrap();
        let end = SeedEnd::Solved {
            after: 74,
            episodes: 175,
            env_steps: 9000,
        };
        let report = SeedReport {
            seed: 3,
            first_episode: 0,
            lengths: vec![10, 20],
            end: Some(end),
        };
        runs.apply(index, report).unwrap();
        let (tag, live) = lit(&runs);
        assert_eq!(tag, Some(Tag::Run));
        let recipe = runs.runs()[index].recipe.id();
        assert_eq!(live[0], ("name".into(), quoted(recipe)));
        assert_eq!(live[1], ("seed".into(), "3".into()));
        assert_eq!(live[2], ("after".into(), "74".into()));
        let (other, _) = runs.next_request().unwrap();
        runs.fail(other, "The worker stopped.".into());
        assert_eq!(
            lit(&runs).1[2],
            ("stopped".into(), "The worker stopped.".into())
        );
    }
}
