//! Writes the page's Python exports for a set of settings, each beside what the page's own
//! model printed for them: `<case>.py` and `<case>.expected`, in the directory named on the
//! command line. `scripts/check-python-exports.sh` runs every script on Gymnasium and NumPy
//! and compares. The DQN scripts (`dqn-*.py`, no `.expected`) need PyTorch, which the test
//! command does not install; it only checks that they compile.
//!
//! `cargo run -p icepole-lessons --example python_exports -- target/python-exports`

use std::fs;
use std::path::{Path, PathBuf};

use icepole::env::frozen_lake::Map;
use icepole_lessons::cliff_walking::RaceConfig;
use icepole_lessons::dqn::params::Recipe;
use icepole_lessons::planning::Problem;
use icepole_lessons::python::templates::{
    CART_POLE, CART_POLE_PUSHES, CART_POLE_TABLE, CLIFF_WALKING, DQN, DQN_SEEDS, FROZEN_LAKE, MDP,
    PLANNING, Q_LEARNING, Q_LEARNING_COMPARE,
};
use icepole_lessons::python::{
    Script, cart_pole, cart_pole_pushes, cart_pole_table, cliff_walking, dqn, dqn_seeds,
    frozen_lake, mdp, planning, q_learning, q_learning_compare,
};
use icepole_lessons::settings::{Lesson, MapChoice, PlanMethod, Settings};

fn write(dir: &Path, name: &str, script: &str, expected: Option<&str>) -> std::io::Result<()> {
    fs::write(dir.join(format!("{name}.py")), script)?;
    if let Some(expected) = expected {
        fs::write(dir.join(format!("{name}.expected")), expected)?;
    }
    Ok(())
}

/// The Planning lesson's exports: both methods on several lakes, firm and slippery, and on the
/// three-state MDP, over a few discounts (gamma = 1 included: it converges on the lake and is
/// refused, or stopped, on the never-ending MDP).
fn planning_cases(dir: &Path) -> Result<(), Box<dyn std::error::Error>> {
    let typed: icepole::env::frozen_lake::Map = "SFFH,FHFF,FFFG".parse()?;
    let lake = |map: &icepole::env::frozen_lake::Map, slippery| Problem::Lake {
        map: map.clone(),
        slippery,
    };
    let cases = [
        ("4x4-1", lake(&Map::four_by_four(), true), 0.95),
        ("4x4-1", lake(&Map::four_by_four(), true), 0.5),
        ("4x4-0", lake(&Map::four_by_four(), false), 0.9),
        ("4x4-0", lake(&Map::four_by_four(), false), 1.0),
        ("8x8-1", lake(&Map::eight_by_eight(), true), 0.99),
        ("8x8-0", lake(&Map::eight_by_eight(), false), 0.95),
        ("typed-1", lake(&typed, true), 1.0),
        ("typed-0", lake(&typed, false), 0.8),
        ("mdp", Problem::ThreeState, 0.9),
        ("mdp", Problem::ThreeState, 0.2),
        ("mdp", Problem::ThreeState, 1.0),
    ];
    for (name, problem, gamma) in &cases {
        for method in PlanMethod::ALL {
            let case = format!("planning-{}-{name}-{gamma}", method.id());
            let script =
                Script::fill(PLANNING.text, &planning::values(problem, method, *gamma))?.text();
            let expected = planning::output(problem, method, *gamma);
            write(dir, &case, &script, Some(&expected))?;
        }
    }
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = PathBuf::from(
        std::env::args()
            .nth(1)
            .ok_or("usage: python_exports <directory>")?,
    );
    fs::create_dir_all(&dir)?;
    let custom: Map = "SFFH,FHFF,FFFG".parse()?;
    let random = MapChoice::Random.build(9)?;
    let lakes = [
        ("4x4", Map::four_by_four()),
        ("8x8", Map::eight_by_eight()),
        ("custom", custom),
        ("random", random),
    ];
    for (name, map) in &lakes {
        for (slippery, seed) in [(true, 3), (false, 11)] {
            let case = format!("frozenlake-{name}-{}-{seed}", u8::from(slippery));
            let script = Script::fill(
                FROZEN_LAKE.text,
                &frozen_lake::values(map, slippery, seed, 5),
            )?
            .text();
            let expected = frozen_lake::random_agent_output(map, slippery, seed, 5);
            write(&dir, &case, &script, Some(&expected))?;
        }
    }
    let runs = [
        ("4x4", true, 0, 0.1, 0.95, 2000),
        ("4x4", false, 1, 0.1, 0.95, 2000),
        ("8x8", true, 2, 0.1, 0.95, 600),
        ("custom", true, 5, 0.5, 0.9, 400),
        ("random", false, 7, 0.2, 0.99, 300),
    ];
    for (name, slippery, seed, alpha, gamma, episodes) in runs {
        let map = lake(&lakes, name)?;
        let settings = Settings {
            slippery,
            seed,
            alpha,
            gamma,
            episodes,
            ..Settings::default()
        };
        let case = format!("qlearning-{name}-{}-{seed}", u8::from(slippery));
        let expected = q_learning::output(map, &settings).ok_or("settings not trainable")?;
        let script =
            Script::fill(&Q_LEARNING.source(), &q_learning::values(map, &settings))?.text();
        write(&dir, &case, &script, Some(&expected))?;
    }
    compare_cases(&dir, &lakes)?;
    pushes_cases(&dir)?;
    // The table size at the slider's ends and in between.
    for bins in [2, 10, 17, 30] {
        let script = Script::fill(CART_POLE_TABLE.text, &cart_pole_table::values(bins))?;
        let expected = format!(
            "{}\n",
            icepole_lessons::cart_pole::table_size::describe(bins)
        );
        write(
            &dir,
            &format!("cartpole-table-{bins}"),
            &script.text(),
            Some(&expected),
        )?;
    }
    for seed in [0, 7, u64::MAX] {
        let case = format!("cartpole-{seed}");
        let script = Script::fill(CART_POLE.text, &cart_pole::values(seed, 20))?.text();
        write(
            &dir,
            &case,
            &script,
            Some(&cart_pole::random_agent_output(seed, 20)),
        )?;
    }
    for (seed, gamma) in [(3, 0.9), (12, 0.5)] {
        let case = format!("mdp-{seed}");
        let script = Script::fill(MDP.text, &mdp::values(seed, 60, gamma))?.text();
        write(
            &dir,
            &case,
            &script,
            Some(&mdp::random_walk_output(seed, 60, gamma)),
        )?;
    }
    for recipe in Recipe::ALL {
        let case = format!("dqn-{}", recipe.id());
        let values = dqn::values(&recipe.config(), recipe.id(), 5);
        write(
            &dir,
            &case,
            &Script::fill(&DQN.source(), &values)?.text(),
            None,
        )?;
    }
    let seeds = dqn_seeds::values(&Default::default(), 0, 10);
    let script = Script::fill(&DQN_SEEDS.source(), &seeds)?.text();
    write(&dir, "dqn-seeds", &script, None)?;
    planning_cases(&dir)?;
    cliff_walking_cases(&dir)?;
    println!("wrote the exports to {}", dir.display());
    Ok(())
}

/// The CartPole pushes: the first episode pushed one way until it ends (the pole falls, or the
/// cart runs off), later episodes after the random agent's, pushed back and forth until the
/// time limit cuts one short, and a seed that wraps.
fn pushes_cases(dir: &Path) -> Result<(), Box<dyn std::error::Error>> {
    use icepole::env::cart_pole::Push;
    use icepole_lessons::cart_pole::sim::{CartPoleSim, Ending};
    let cases: [(u64, usize, &[Push]); 4] = [
        (0, 0, &[Push::Right]),
        (7, 3, &[Push::Left, Push::Right]),
        (12, 1, &[Push::Left, Push::Left, Push::Right, Push::Right]),
        (u64::MAX, 2, &[Push::Right, Push::Left, Push::Left]),
    ];
    for (seed, earlier, pattern) in cases {
        let mut sim = CartPoleSim::new(seed);
        sim.run_random_episodes(earlier);
        // Push with the pattern, over and over, until the episode ends.
        for push in pattern.iter().cycle() {
            if sim.push(*push) != Ending::Running {
                break;
            }
        }
        let script = Script::fill(CART_POLE_PUSHES.text, &cart_pole_pushes::values(&sim, seed))?;
        let expected = cart_pole_pushes::output(seed, sim.episode(), sim.pushes());
        write(
            dir,
            &format!("cartpole-pushes-{seed}-{earlier}"),
            &script.text(),
            Some(&expected),
        )?;
    }
    // Pushed the way the pole leans: it stays up until the time limit cuts the episode short.
    let mut sim = CartPoleSim::new(4);
    loop {
        let [_, _, theta, theta_dot] = sim.state();
        let push = if theta + theta_dot > 0.0 {
            Push::Right
        } else {
            Push::Left
        };
        if sim.push(push) != Ending::Running {
            break;
        }
    }
    if sim.ending() != Ending::Truncated {
        return Err("the balancing pushes did not reach the time limit".into());
    }
    let script = Script::fill(CART_POLE_PUSHES.text, &cart_pole_pushes::values(&sim, 4))?;
    let expected = cart_pole_pushes::output(4, sim.episode(), sim.pushes());
    write(
        dir,
        "cartpole-pushes-balanced",
        &script.text(),
        Some(&expected),
    )?;
    Ok(())
}

/// The Q-learning comparison: both sides over a few seeds, on each kind of lake, with other
/// hyperparameters, and with seeds that wrap round past the largest.
fn compare_cases(dir: &Path, lakes: &[(&str, Map)]) -> Result<(), Box<dyn std::error::Error>> {
    let cases = [
        // (lake, first seed, seeds per side, alpha, gamma, episodes)
        ("4x4", 0, 3, 0.1, 0.95, 1000),
        ("8x8", 4, 2, 0.1, 0.95, 400),
        ("custom", 9, 3, 0.5, 0.9, 300),
        ("random", 2, 2, 0.2, 0.99, 250),
        ("4x4", u64::MAX, 2, 0.1, 0.95, 200),
    ];
    for (name, seed, seeds, alpha, gamma, episodes) in cases {
        let map = lake(lakes, name)?;
        let settings = Settings {
            seed,
            alpha,
            gamma,
            episodes,
            ..Settings::default()
        };
        let values = q_learning_compare::values(map, &settings, seeds);
        let script = Script::fill(&Q_LEARNING_COMPARE.source(), &values)?.text();
        let expected =
            q_learning_compare::output(map, &settings, seeds).ok_or("settings not trainable")?;
        write(
            dir,
            &format!("qlearning-compare-{name}-{seed}"),
            &script,
            Some(&expected),
        )?;
    }
    Ok(())
}

/// The CliffWalking race: every script runs all three agents. Fewer seeds and episodes than the
/// page's 20 x 500 keep the check to seconds; the cases cover Example 6.6, slippery ground
/// (far longer episodes), other alpha, gamma and epsilon, no exploration at all (ties
/// everywhere) and seeds that wrap round past the largest.
fn cliff_walking_cases(dir: &Path) -> Result<(), Box<dyn std::error::Error>> {
    let cases = [
        // (name, first seed, seeds, episodes, alpha, gamma, epsilon, slippery)
        ("book", 0, 2, 500, 0.5, 1.0, 0.1, false),
        ("slippery", 5, 2, 60, 0.5, 1.0, 0.1, true),
        ("tuned", 11, 2, 150, 0.2, 0.9, 0.3, false),
        ("greedy", u64::MAX, 2, 40, 0.5, 1.0, 0.0, false),
        ("last-seed", u64::MAX, 1, 20, 0.5, 1.0, 0.1, true),
    ];
    for (name, seed, seeds, episodes, alpha, gamma, epsilon, slippery) in cases {
        let settings = Settings {
            seed,
            seeds,
            episodes,
            alpha,
            gamma,
            epsilon,
            slippery,
            ..Settings::default().switched_to(Lesson::CliffWalking)
        };
        let config = RaceConfig::from_settings(&settings);
        let script = Script::fill(CLIFF_WALKING.text, &cliff_walking::values(&config))?.text();
        let expected = cliff_walking::output(&config)?;
        write(
            dir,
            &format!("cliffwalking-{name}"),
            &script,
            Some(&expected),
        )?;
    }
    Ok(())
}

/// The lake of `lakes` called `name`.
fn lake<'a>(lakes: &'a [(&str, Map)], name: &str) -> Result<&'a Map, &'static str> {
    lakes
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, map)| map)
        .ok_or("no such lake")
}
