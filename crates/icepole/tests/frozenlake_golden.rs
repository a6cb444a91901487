//! FrozenLake against Gymnasium 1.x: the table P, seeded episodes step by step with the ANSI
//! render, and random maps (golden/frozenlake_*.json, from scripts/gymnasium_golden.py).

use core::num::NonZeroUsize;

use icepole::env::Environment;
use icepole::env::frozen_lake::{Direction, FrozenLake, FrozenLakeOptions, Map, RewardSchedule};
use icepole::env::time_limit::TimeLimit;
use icepole::rng::Pcg64;
use rand_core::SeedableRng;
use serde_json::Value;

fn cases(text: &str) -> Vec<Value> {
    let root: Value = serde_json::from_str(text).expect("golden JSON parses");
    root["cases"].as_array().expect("cases").clone()
}

fn map_named(name: &str) -> Map {
    match name {
        "4x4" => Map::four_by_four(),
        "8x8" => Map::eight_by_eight(),
        rows => rows.parse().expect("golden map parses"),
    }
}

#[test]
fn transition_tables_match_gymnasium_entry_for_entry() {
    let cases = cases(include_str!("golden/frozenlake_tables.json"));
    assert_eq!(cases.len(), 10);
    for case in cases {
        let map = map_named(case["map"].as_str().unwrap());
        let slippery = case["slippery"].as_bool().unwrap();
        let env = match case["success_rate"].as_f64() {
            None => FrozenLake::new(map, slippery),
            Some(success_rate) => {
                let r: Vec<f64> = case["reward_schedule"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|v| v.as_f64().unwrap())
                    .collect();
                let rewards = RewardSchedule {
                    goal: r[0],
                    hole: r[1],
                    frozen: r[2],
                };
                FrozenLake::with_options(
                    map,
                    FrozenLakeOptions {
                        slippery,
                        success_rate,
                        rewards,
                    },
                )
                .unwrap()
            }
        };
        let table = case["P"].as_array().unwrap();
        assert_eq!(env.mdp().n_states(), table.len());
        for (s, actions) in table.iter().enumerate() {
            for (a, entries) in actions.as_array().unwrap().iter().enumerate() {
                let ours = env.mdp().outcomes(s, a);
                let theirs = entries.as_array().unwrap();
                assert_eq!(ours.len(), theirs.len(), "P[{s}][{a}] length");
                for (t, e) in ours.iter().zip(theirs) {
                    let e = e.as_array().unwrap();
                    assert_eq!(t.probability, e[0].as_f64().unwrap(), "P[{s}][{a}] prob");
                    assert_eq!(
                        t.next_state as u64,
                        e[1].as_u64().unwrap(),
                        "P[{s}][{a}] s'"
                    );
                    assert_eq!(t.reward, e[2].as_f64().unwrap(), "P[{s}][{a}] reward");
                    assert_eq!(t.terminated, e[3].as_bool().unwrap(), "P[{s}][{a}] done");
                }
            }
        }
    }
}

#[test]
fn seeded_episodes_match_gymnasium_step_by_step() {
    let cases = cases(include_str!("golden/frozenlake_episodes.json"));
    let mut both_flags_seen = false;
    for case in cases {
        let map = map_named(case["map"].as_str().unwrap());
        let slippery = case["slippery"].as_bool().unwrap();
        let limit =
            NonZeroUsize::new(case["max_episode_steps"].as_u64().unwrap() as usize).unwrap();
        let mut env = TimeLimit::new(FrozenLake::new(map, slippery), limit);
        // reset(seed) once; later resets keep drawing from the same generator.
        let mut rng = Pcg64::seed_from_u64(case["seed"].as_u64().unwrap());
        for (k, episode) in case["episodes"].as_array().unwrap().iter().enumerate() {
            let obs = env.reset(&mut rng);
            let context = format!(
                "{} slippery={slippery} seed={} episode {k}",
                case["map"], case["seed"]
            );
            assert_eq!(
                obs as u64,
                episode["reset_obs"].as_u64().unwrap(),
                "{context}"
            );
            assert_eq!(
                env.inner().last_probability(),
                episode["reset_prob"].as_f64().unwrap(),
                "{context}: reset's info[\"prob\"]"
            );
            assert_eq!(
                env.inner().render_ansi(),
                episode["reset_render"].as_str().unwrap()
            );
            for (t, expected) in episode["steps"].as_array().unwrap().iter().enumerate() {
                let action =
                    Direction::try_from(expected["action"].as_u64().unwrap() as usize).unwrap();
                let step = env.step(action, &mut rng);
                let got = (
                    step.observation as u64,
                    step.reward,
                    step.terminated,
                    step.truncated,
                );
                let want = (
                    expected["obs"].as_u64().unwrap(),
                    expected["reward"].as_f64().unwrap(),
                    expected["terminated"].as_bool().unwrap(),
                    expected["truncated"].as_bool().unwrap(),
                );
                assert_eq!(got, want, "{context} step {t}");
                assert_eq!(
                    env.inner().last_probability(),
                    expected["prob"].as_f64().unwrap(),
                    "{context} step {t}: info[\"prob\"]"
                );
                assert_eq!(
                    env.inner().render_ansi(),
                    expected["render"].as_str().unwrap()
                );
                both_flags_seen |= step.terminated && step.truncated;
            }
        }
    }
    assert!(
        both_flags_seen,
        "the golden file has a step that is terminated and truncated"
    );
}

#[test]
fn random_maps_match_gymnasium() {
    let cases = cases(include_str!("golden/frozenlake_random_maps.json"));
    assert!(cases.len() > 100);
    for case in cases {
        let size = case["size"].as_u64().unwrap() as usize;
        let p = case["p"].as_f64().unwrap();
        let seed = case["seed"].as_u64().unwrap();
        let rows: Vec<&str> = case["rows"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| r.as_str().unwrap())
            .collect();
        let map = Map::random(size, p, &mut Pcg64::seed_from_u64(seed)).unwrap();
        assert_eq!(map.row_strings(), rows, "size {size} p {p} seed {seed}");
    }
}
