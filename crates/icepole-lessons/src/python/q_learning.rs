//! The Q-learning lesson's run in Python: the lesson's loop on today's Gymnasium API, with the
//! exploration noise drawn from the generator `env.reset(seed=...)` creates, as icepole draws
//! it, so the returns and the `Rewards: [...]` line are the page's.

use icepole::agents::dqn::PythonFloat;
use icepole::agents::{RewardsLine, bucket_goal_counts};
use icepole::env::frozen_lake::Map;

use super::frozen_lake::{make_env, python_bool};
use super::script::float;
use crate::q_learning::training::Training;
use crate::settings::Settings;

/// The values of the Q-learning template (`python/q_learning.py`) for the run `settings` name
/// on `map`.
pub fn values(map: &Map, settings: &Settings) -> Vec<(&'static str, String)> {
    let s = settings;
    vec![
        ("MAP", map.to_string()),
        ("SLIPPERY", python_bool(s.slippery).to_string()),
        ("ALPHA", float(s.alpha)),
        ("GAMMA", float(s.gamma)),
        ("EPISODES", s.episodes.to_string()),
        ("SEED", s.seed.to_string()),
        ("MAKE_ENV", make_env(map, s.slippery)),
    ]
}

/// What the Q-learning script prints, from the page's own model ([`Training`]) running the same settings:
/// the returns (each as Python's `repr`, so the check can compare them as numbers) and the
/// lesson's Rewards line. `None` when the settings cannot be trained.
pub fn output(map: &Map, settings: &Settings) -> Option<String> {
    let mut t = Training::new(map.clone(), settings.slippery, settings.seed, settings).ok()?;
    t.advance_while(4096, || true);
    let returns = t.run.returns();
    let list: Vec<String> = returns
        .iter()
        .map(|r| PythonFloat(*r).to_string())
        .collect();
    let counts = bucket_goal_counts(returns, 10);
    Some(format!(
        "Returns: [{}]\n{}\n",
        list.join(", "),
        RewardsLine(&counts)
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::python::script::Script;
    use crate::python::templates::Q_LEARNING;

    #[test]
    fn the_script_names_the_settings_and_the_output_ends_with_the_rewards_line() {
        let s = Settings {
            episodes: 200,
            slippery: false,
            seed: 4,
            ..Settings::default()
        };
        let text = Script::fill(&Q_LEARNING.source(), &values(&Map::four_by_four(), &s))
            .unwrap()
            .text();
        assert!(
            text.contains("ALPHA = 0.1\nGAMMA = 0.95\nEPISODES = 200\nSEED = 4\n"),
            "{text}"
        );
        assert!(text.contains("is_slippery=False"));
        let out = output(&Map::four_by_four(), &s).unwrap();
        let last = out.lines().last().unwrap();
        assert!(last.starts_with("Rewards: ["), "{last}");
    }
}
