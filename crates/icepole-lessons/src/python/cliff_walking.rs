//! The CliffWalking lesson's race in Python: the three agents on the page's seeds with the
//! page's settings, each run drawing from the generator `env.reset(seed=...)` creates in the
//! order icepole draws, so the script prints, run for run, what the page's own runs give.

use icepole::agents::TdAlgorithm;
use icepole::agents::dqn::PythonFloat;
use icepole::env::cliff_walking::START;

use super::script::{Tag, float, python_bool, python_number};
use super::seeds::Seeds;
use crate::cliff_walking::race_config::RaceConfig;
use crate::cliff_walking::run::CliffRun;
use crate::cliff_walking::tally::{Tally, greedy_walk};
use crate::cliff_walking::view::{SETTLED, recent_means};

/// The episodes at the end of each run whose sums the script prints one by one.
const LAST_EPISODES: usize = 5;

/// The seeds every agent runs.
fn seeds(config: &RaceConfig) -> Seeds {
    Seeds {
        first: config.first_seed,
        count: config.seeds as u64,
    }
}

/// The values of the race's template (`python/cliff_walking.py`) for the race `config`
/// describes (the page's own, episodes already capped).
pub fn values(config: &RaceConfig) -> Vec<(&'static str, String)> {
    vec![
        ("EPISODES", config.episodes.to_string()),
        ("SEED_TEXT", seeds(config).text()),
        ("EPSILON", float(config.epsilon)),
        ("ALPHA", float(config.alpha)),
        ("GAMMA", float(config.gamma)),
        ("SLIPPERY", python_bool(config.slippery).to_string()),
        ("SEEDS", seeds(config).expression()),
    ]
}

/// The download's name, which names the settings:
/// `icepole-cliffwalking-firm-epsilon-0.1-alpha-0.5-gamma-1-500-episodes-seeds-0-19.py`.
pub fn file_name(config: &RaceConfig) -> String {
    let ground = if config.slippery { "slippery" } else { "firm" };
    let seeds = seeds(config).text().replace(" to ", "-");
    format!(
        "icepole-cliffwalking-{ground}-epsilon-{}-alpha-{}-gamma-{}-{}-episodes-seeds-{seeds}.py",
        config.epsilon, config.alpha, config.gamma, config.episodes
    )
}

/// The line of the script where `algorithm`'s update differs from the other two: its target.
pub fn target_tag(algorithm: TdAlgorithm) -> Tag {
    match algorithm {
        TdAlgorithm::QLearning => Tag::QLearningTarget,
        TdAlgorithm::Sarsa => Tag::SarsaTarget,
        TdAlgorithm::ExpectedSarsa => Tag::ExpectedSarsaTarget,
    }
}

/// Sums of rewards as a Python list of ints prints them: `[-13, -15]`.
fn int_list(values: &[f64]) -> String {
    let items: Vec<String> = values.iter().map(|x| python_number(*x)).collect();
    format!("[{}]", items.join(", "))
}

/// What the race's script prints, from the page's own runs ([`CliffRun`], [`Tally`]) of the
/// same settings: per agent and seed, the sum of rewards over all episodes, the last few, the
/// table's value of the start (a float, so the check sees the table's every bit that feeds
/// it) and the greedy path with its return; then the page's status line of means. An error when the
/// settings cannot be trained, or a run stopped at the page's step limit (the script has none).
pub fn output(config: &RaceConfig) -> Result<String, String> {
    let mut out = String::new();
    let mut tally = Tally::new(config.seeds, config.slippery);
    for spec in config.specs() {
        let mut run = CliffRun::new(config, spec)?;
        while !run.is_finished() {
            run.advance_episode(usize::MAX);
        }
        if run.hit_step_limit() {
            return Err(format!(
                "seed {} stopped at the page's step limit",
                spec.seed
            ));
        }
        let start_value = PythonFloat(run.q_table().max(START));
        let report = run.report();
        let sums = &report.reward_sums;
        let walk = greedy_walk(&report.policy, config.slippery, spec.seed)
            .ok_or("the learnt table has no greedy policy")?;
        let ending = match walk.episode_return() {
            Some(r) => format!("return {}", python_number(r)),
            None => "never reaches the goal".to_string(),
        };
        let states: Vec<String> = walk.states.iter().map(usize::to_string).collect();
        out.push_str(&format!(
            "{}, seed {}: sum of rewards over all {} episodes {}, last five {}, value of the start max Q[{START}] = {start_value}\n  greedy path, {} moves, {ending}: {}\n",
            spec.algorithm.name(),
            spec.seed,
            config.episodes,
            python_number(sums.iter().sum()),
            int_list(&sums[sums.len().saturating_sub(LAST_EPISODES)..]),
            walk.steps(),
            states.join(" "),
        ));
        tally.absorb(report);
    }
    let means: Vec<String> = recent_means(&tally)
        .ok_or("no episode finished")?
        .into_iter()
        .map(|(name, mean)| format!("{name} {mean}"))
        .collect();
    out.push_str(&format!(
        "Mean sum of rewards over the last {} episodes: {}\n",
        SETTLED.min(config.episodes),
        means.join(", ")
    ));
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::python::script::Script;
    use crate::python::templates::CLIFF_WALKING;
    use crate::settings::{Lesson, Settings};

    fn config(seed: u64, seeds: u32, episodes: u32, epsilon: f64, slippery: bool) -> RaceConfig {
        let s = Settings::default().switched_to(Lesson::CliffWalking);
        RaceConfig::from_settings(&Settings {
            seed,
            seeds,
            episodes,
            epsilon,
            slippery,
            ..s
        })
    }

    #[test]
    fn the_script_names_the_pages_settings_and_each_agents_target() {
        let c = config(0, 20, 500, 0.1, false);
        let script = Script::fill(CLIFF_WALKING.text, &values(&c)).unwrap();
        let text = script.text();
        assert!(
            text.contains(
                "EPISODES = 500\nALPHA = 0.5\nEPSILON = 0.1\nGAMMA = 1.0\nSLIPPERY = False\nSEEDS = range(0, 20)\n"
            ),
            "{text}"
        );
        assert!(text.contains("500 episodes per run, seeds 0 to 19, epsilon 0.1,"));
        assert!(text.contains("gym.make(\"CliffWalking-v1\", is_slippery=SLIPPERY)"));
        let target = |a| {
            script.lines[script.line_of(target_tag(a)).unwrap()]
                .text
                .trim()
        };
        assert_eq!(target(TdAlgorithm::QLearning), "target = Q[s1].max()");
        assert_eq!(
            target(TdAlgorithm::Sarsa),
            "target = 0.0 if terminated else Q[s1, a1]"
        );
        assert_eq!(
            target(TdAlgorithm::ExpectedSarsa),
            "target = expected_value(Q[s1])"
        );
        assert!(
            script.lines[script.line_of(Tag::Summary).unwrap()]
                .text
                .starts_with("print(f\"Mean sum of rewards over the last {min(SETTLED, EPISODES)} episodes: {means}\")")
        );
        assert_eq!(
            file_name(&c),
            "icepole-cliffwalking-firm-epsilon-0.1-alpha-0.5-gamma-1-500-episodes-seeds-0-19.py"
        );
    }

    #[test]
    fn seeds_that_wrap_are_listed_and_one_seed_is_named_alone() {
        let c = config(u64::MAX, 2, 10, 0.25, true);
        let text = Script::fill(CLIFF_WALKING.text, &values(&c))
            .unwrap()
            .text();
        assert!(
            text.contains("SEEDS = [18446744073709551615, 0]\n"),
            "{text}"
        );
        assert!(text.contains("EPSILON = 0.25\n") && text.contains("SLIPPERY = True\n"));
        let last = config(u64::MAX, 1, 10, 0.1, false);
        assert_eq!(
            seeds(&last).expression(),
            "range(18446744073709551615, 2**64)"
        );
        assert!(file_name(&last).ends_with("-10-episodes-seeds-18446744073709551615.py"));
    }

    /// The output is the page's: its greedy paths are the tally's and its last line the
    /// status line's means.
    #[test]
    fn the_output_has_each_run_and_the_pages_means() {
        let c = config(3, 2, 40, 0.1, false);
        let out = output(&c).unwrap();
        let lines: Vec<&str> = out.lines().collect();
        assert_eq!(lines.len(), 3 * 2 * 2 + 1);
        assert!(
            lines[0].starts_with("Q-learning, seed 3: sum of rewards over all 40 episodes -"),
            "{}",
            lines[0]
        );
        assert!(lines[1].starts_with("  greedy path, "), "{}", lines[1]);
        assert!(lines[6].starts_with("SARSA, seed 4: "), "{}", lines[6]);
        let mut race = crate::cliff_walking::Race::new(c);
        race.work(|| true);
        let means: Vec<String> = recent_means(race.tally())
            .unwrap()
            .iter()
            .map(|(n, m)| format!("{n} {m}"))
            .collect();
        assert_eq!(
            *lines.last().unwrap(),
            format!(
                "Mean sum of rewards over the last 40 episodes: {}",
                means.join(", ")
            )
        );
        let path = &race.tally().paths(TdAlgorithm::QLearning)[0].walk;
        let states: Vec<String> = path.states.iter().map(usize::to_string).collect();
        assert!(out.contains(&states.join(" ")));
    }

    #[test]
    fn settings_that_cannot_be_trained_have_no_output() {
        let bad = RaceConfig {
            alpha: 0.0,
            ..config(0, 1, 5, 0.1, false)
        };
        assert!(output(&bad).unwrap_err().contains("alpha"));
    }
}
