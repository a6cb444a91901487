//! Q-learning and value iteration against the lesson's loop and a value iteration run in
//! Python on Gymnasium's P (golden/frozenlake_qlearning.json,
//! frozenlake_qlearning_generator.json, frozenlake_value_iteration.json).

use icepole::agents::{
    NoiseSampler, QLearning, QLearningConfig, bucket_goal_counts, discounted, finite_horizon,
};
use icepole::env::frozen_lake::{FrozenLake, Map};
use icepole::mdp::TabularEnvironment;
use icepole::rng::Pcg64;
use rand_core::SeedableRng;
use serde_json::Value;

fn cases(text: &str) -> Vec<Value> {
    let root: Value = serde_json::from_str(text).expect("golden JSON parses");
    root["cases"].as_array().expect("cases").clone()
}

fn f64s(value: &Value) -> Vec<f64> {
    value
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect()
}

/// A finished run against one case of a Q-learning golden file: the step count, the goal
/// counts, every return and the final table.
fn assert_run_matches<E: TabularEnvironment>(run: &QLearning<E>, case: &Value, context: &str) {
    assert_eq!(
        run.env_steps(),
        case["env_steps"].as_u64().unwrap(),
        "{context}"
    );
    let counts: Vec<u64> = bucket_goal_counts(run.returns(), 10)
        .iter()
        .map(|&c| c as u64)
        .collect();
    let expected: Vec<u64> = case["goal_counts"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_u64().unwrap())
        .collect();
    assert_eq!(counts, expected, "{context}");
    let returns = f64s(&case["returns"]);
    assert_eq!(run.returns().len(), returns.len(), "{context}: episodes");
    // Exactly: the discount's power is correctly rounded, as Python's gamma**t is.
    for (ours, theirs) in run.returns().iter().zip(returns) {
        assert_eq!(*ours, theirs, "{context}: return");
    }
    let q: Vec<f64> = case["q"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(f64s)
        .collect();
    assert_eq!(
        run.q_table().values(),
        q.as_slice(),
        "{context}: final Q table"
    );
}

#[test]
fn q_learning_reproduces_the_lessons_loop_on_gymnasium() {
    for case in cases(include_str!("golden/frozenlake_qlearning.json")) {
        let slippery = case["slippery"].as_bool().unwrap();
        let seed = case["seed"].as_u64().unwrap();
        let env = FrozenLake::four_by_four(slippery).with_time_limit();
        let config = QLearningConfig {
            noise_sampler: NoiseSampler::LegacyPolar,
            ..QLearningConfig::lesson()
        };
        let mut run = QLearning::new(env, config).unwrap();
        run.run(&mut Pcg64::seed_from_u64(seed));
        assert_run_matches(&run, &case, &format!("slippery={slippery} seed={seed}"));
    }
}

/// The lesson's loop with `rng.standard_normal((1, 4))` for `randn`, on three maps: the
/// lesson's default settings, so these are the runs the page and the CLI make.
#[test]
fn q_learning_with_numpys_ziggurat_reproduces_gymnasium_and_generator() {
    let cases = cases(include_str!("golden/frozenlake_qlearning_generator.json"));
    assert_eq!(cases.len(), 7);
    for case in cases {
        assert_eq!(case["noise"], "generator");
        let slippery = case["slippery"].as_bool().unwrap();
        let seed = case["seed"].as_u64().unwrap();
        let map = match case["map"].as_str().unwrap() {
            "4x4" => Map::four_by_four(),
            "8x8" => Map::eight_by_eight(),
            rows => rows.parse().expect("golden map parses"),
        };
        let env = FrozenLake::new(map, slippery).with_time_limit();
        let mut run = QLearning::new(env, QLearningConfig::lesson()).unwrap();
        run.run(&mut Pcg64::seed_from_u64(seed));
        let context = format!("map {} slippery={slippery} seed={seed}", case["map"]);
        assert_run_matches(&run, &case, &context);
    }
}

#[test]
fn value_iteration_matches_python_on_gymnasiums_table() {
    for case in cases(include_str!("golden/frozenlake_value_iteration.json")) {
        let env = match case["map"].as_str().unwrap() {
            "4x4" => FrozenLake::four_by_four(true),
            _ => FrozenLake::eight_by_eight(true),
        };
        let solution = match case["horizon"].as_u64() {
            Some(h) => finite_horizon(env.mdp(), h as usize),
            None => discounted(env.mdp(), case["gamma"].as_f64().unwrap()).unwrap(),
        };
        let context = format!(
            "{} horizon {:?} gamma {:?}",
            case["map"], case["horizon"], case["gamma"]
        );
        for (ours, theirs) in solution.values.iter().zip(f64s(&case["values"])) {
            assert!(
                (ours - theirs).abs() < 1e-10,
                "{context}: {ours} vs {theirs}"
            );
        }
        let policy: Vec<usize> = case["policy"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_u64().unwrap() as usize)
            .collect();
        assert_eq!(solution.policy, policy, "{context}");
    }
}

/// The optima in docs/gymnasium-frozenlake.md ("Optimal values"), typed in from there, not
/// generated.
#[test]
fn value_iteration_gives_the_published_optima() {
    let small = FrozenLake::four_by_four(true);
    let large = FrozenLake::eight_by_eight(true);
    let start = |s: &icepole::agents::Solution, env: &FrozenLake| s.start_value(env.mdp());
    let close = |x: f64, y: f64| (x - y).abs() < 5e-7;
    assert!(close(
        start(&finite_horizon(small.mdp(), 100), &small),
        0.744190
    ));
    assert!(close(
        start(&finite_horizon(large.mdp(), 200), &large),
        0.913220
    ));
    assert!(close(
        start(&discounted(small.mdp(), 1.0).unwrap(), &small),
        14.0 / 17.0
    ));
    assert!(close(
        start(&discounted(small.mdp(), 0.999).unwrap(), &small),
        0.785533
    ));
    assert!(close(
        start(&discounted(large.mdp(), 0.999).unwrap(), &large),
        0.892635
    ));
    assert!(close(
        start(&discounted(small.mdp(), 0.99).unwrap(), &small),
        0.542026
    ));
    assert!(close(
        start(&discounted(large.mdp(), 0.99).unwrap(), &large),
        0.414640
    ));
    let policy = [0, 3, 3, 3, 0, 0, 0, 0, 3, 1, 0, 0, 0, 2, 1, 0];
    assert_eq!(discounted(small.mdp(), 1.0).unwrap().policy, policy);
    assert_eq!(discounted(small.mdp(), 0.99).unwrap().policy, policy);
}

#[test]
fn value_iteration_on_the_lesson_mdp_matches_python() {
    let mdp = icepole::mdp::Mdp::lesson();
    for case in cases(include_str!("golden/mdp_lesson_value_iteration.json")) {
        let gamma = case["gamma"].as_f64().unwrap();
        let solution = discounted(&mdp, gamma).unwrap();
        for (ours, theirs) in solution.values.iter().zip(f64s(&case["values"])) {
            assert!(
                (ours - theirs).abs() < 1e-9,
                "gamma {gamma}: {ours} vs {theirs}"
            );
        }
        let policy: Vec<usize> = case["policy"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_u64().unwrap() as usize)
            .collect();
        assert_eq!(solution.policy, policy, "gamma {gamma}");
    }
}

#[path = "agents_golden/planning.rs"]
mod planning;
