//! Properties that hold for every map, seed and MDP: tables are distributions over existing
//! states, episodes stay in range, and a seed gives the same run twice.

use icepole::agents::{QLearning, QLearningConfig, RandomAgent, finite_horizon};
use icepole::env::Environment;
use icepole::env::frozen_lake::{Direction, FrozenLake, Map, Tile};
use icepole::mdp::{Mdp, MdpEnv, TabularEnvironment, categorical_sample};
use icepole::rng::Pcg64;
use proptest::prelude::*;
use rand_core::SeedableRng;

/// Any rectangular map with one S and at least one G, as text.
fn any_map() -> impl Strategy<Value = Map> {
    (1usize..7, 2usize..7)
        .prop_flat_map(|(rows, cols)| {
            let cells = rows * cols;
            (
                Just(cols),
                proptest::collection::vec(prop_oneof![Just('F'), Just('H'), Just('G')], cells),
                0..cells,
                0..cells,
            )
        })
        .prop_filter_map(
            "start and goal must differ",
            |(cols, mut letters, start, goal)| {
                (start != goal).then(|| {
                    letters[start] = 'S';
                    letters[goal] = 'G';
                    let rows: Vec<String> =
                        letters.chunks(cols).map(|r| r.iter().collect()).collect();
                    Map::from_rows(&rows).expect("one S and a G make a valid map")
                })
            },
        )
}

/// Every outcome list of `mdp` passes `Mdp::new`'s checks (sum to 1, states in range).
fn assert_valid(mdp: &Mdp) {
    let rebuilt = Mdp::new(
        mdp.n_states(),
        mdp.n_actions(),
        mdp.initial().to_vec(),
        mdp.all_outcomes().to_vec(),
    );
    assert_eq!(rebuilt.as_ref(), Ok(mdp));
}

/// A random episode's observations, rewards and flags.
fn random_episode<E: TabularEnvironment>(env: &mut E, seed: u64) -> Vec<(usize, f64, bool, bool)> {
    let mut rng = Pcg64::seed_from_u64(seed);
    let mut trace = vec![(env.reset(&mut rng), 0.0, false, false)];
    while let Some(action) = RandomAgent.act(env, &mut rng) {
        let step = env.step(action, &mut rng);
        trace.push((
            step.observation,
            step.reward,
            step.terminated,
            step.truncated,
        ));
        if step.terminated || step.truncated {
            break;
        }
    }
    trace
}

proptest! {
    #[test]
    fn tables_are_distributions_over_existing_states(map in any_map(), slippery: bool) {
        let env = FrozenLake::new(map.clone(), slippery);
        assert_valid(env.mdp());
        prop_assert_eq!(env.mdp().n_states(), map.rows() * map.cols());
        for (s, tile) in map.tiles().iter().enumerate() {
            for a in 0..4 {
                let outcomes = env.mdp().outcomes(s, a);
                let expected_len = if tile.is_terminal() { 1 } else if slippery { 3 } else { 1 };
                prop_assert_eq!(outcomes.len(), expected_len);
                for t in outcomes {
                    let arrived = map.tiles()[t.next_state];
                    prop_assert_eq!(t.reward, f64::from(u8::from(arrived == Tile::Goal && !tile.is_terminal())));
                }
            }
        }
    }

    #[test]
    fn text_maps_round_trip(map in any_map()) {
        prop_assert_eq!(map.to_string().parse::<Map>(), Ok(map));
    }

    #[test]
    fn episodes_stay_in_range_and_repeat_with_their_seed(map in any_map(), slippery: bool, seed: u64) {
        let mut env = FrozenLake::new(map.clone(), slippery).with_time_limit();
        let trace = random_episode(&mut env, seed);
        prop_assert!(trace.len() <= 101);
        for &(s, r, terminated, _) in &trace {
            prop_assert!(s < map.len());
            prop_assert!(r == 0.0 || r == 1.0);
            prop_assert_eq!(terminated, map.tiles()[s].is_terminal() && trace.len() > 1);
        }
        let last = trace.last().unwrap();
        prop_assert!(last.2 || last.3, "an episode ends terminated or truncated");
        prop_assert_eq!(random_episode(&mut env, seed), trace);
    }

    #[test]
    fn random_maps_are_square_with_a_path(size in 2usize..10, p in 0.45f64..1.2, seed: u64) {
        let map = Map::random(size, p, &mut Pcg64::seed_from_u64(seed)).unwrap();
        prop_assert_eq!((map.rows(), map.cols()), (size, size));
        prop_assert_eq!(map.tile(0, 0), Some(Tile::Start));
        prop_assert_eq!(map.tile(size - 1, size - 1), Some(Tile::Goal));
        // On firm ice the goal is reachable exactly when some plan gets there for sure.
        let env = FrozenLake::new(map.clone(), false);
        let best = finite_horizon(env.mdp(), size * size);
        prop_assert_eq!(best.start_value(env.mdp()), 1.0);
        prop_assert_eq!(Map::random(size, p, &mut Pcg64::seed_from_u64(seed)).unwrap(), map);
    }

    #[test]
    fn the_lesson_mdp_samples_in_range_and_repeats(seed: u64, actions in proptest::collection::vec(0usize..2, 1..50)) {
        let run = |seed: u64| {
            let mut env = MdpEnv::new(Mdp::lesson());
            let mut rng = Pcg64::seed_from_u64(seed);
            let mut states = vec![env.reset(&mut rng)];
            for &a in &actions {
                let action = env.checked_action(a).unwrap();
                states.push(env.step(action, &mut rng).observation);
            }
            states
        };
        let states = run(seed);
        prop_assert_eq!(states[0], 0);
        prop_assert!(states.iter().all(|&s| s < 3));
        prop_assert_eq!(run(seed), states);
    }

    #[test]
    fn q_learning_repeats_with_its_seed(slippery: bool, seed: u64) {
        let run = |seed: u64| {
            let env = FrozenLake::four_by_four(slippery).with_time_limit();
            let config = QLearningConfig { episodes: 30, ..QLearningConfig::lesson() };
            let mut run = QLearning::new(env, config).unwrap();
            run.run(&mut Pcg64::seed_from_u64(seed));
            (run.returns().to_vec(), run.q_table().clone())
        };
        let first = run(seed);
        prop_assert_eq!(first.0.len(), 30);
        prop_assert!(first.1.values().iter().all(|q| (0.0..=1.0).contains(q)));
        prop_assert_eq!(run(seed), first);
    }

    #[test]
    fn categorical_sample_picks_the_first_cumulative_above_u(weights in proptest::collection::vec(0.0f64..1.0, 1..6), u in 0.0f64..1.0) {
        let total: f64 = weights.iter().sum();
        prop_assume!(total > 0.0);
        let probabilities: Vec<f64> = weights.iter().map(|w| w / total).collect();
        let i = categorical_sample(probabilities.iter().copied(), u);
        let cumulative: f64 = probabilities[..=i].iter().sum();
        prop_assert!(cumulative > u || i == 0);
        prop_assert!(i == 0 || probabilities[..i].iter().sum::<f64>() <= u);
    }
}

#[test]
fn direction_round_trips_through_its_number() {
    for d in Direction::ALL {
        assert_eq!(Direction::try_from(d.index()), Ok(d));
    }
}
