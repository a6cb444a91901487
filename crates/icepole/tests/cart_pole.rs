//! CartPole against Gymnasium 1.4, step for step (tests/golden/cartpole_*.json, written by
//! scripts/gymnasium_cartpole_golden.py).

use icepole::env::Environment;
use icepole::env::cart_pole::{
    CartPole, CartPoleConfig, CartPoleError, Integrator, Push, ResetBounds, THETA_THRESHOLD_RADIANS,
};
use serde_json::Value;

/// An RNG for `step`, which draws nothing: any draw would be a bug, so it panics.
struct NoDraws;

impl rand_core::TryRng for NoDraws {
    type Error = core::convert::Infallible;
    fn try_next_u32(&mut self) -> Result<u32, Self::Error> {
        panic!("CartPole::step must not draw random numbers")
    }
    fn try_next_u64(&mut self) -> Result<u64, Self::Error> {
        panic!("CartPole::step must not draw random numbers")
    }
    fn try_fill_bytes(&mut self, _: &mut [u8]) -> Result<(), Self::Error> {
        panic!("CartPole::step must not draw random numbers")
    }
}

fn golden(name: &str) -> Value {
    let path = format!("{}/tests/golden/{name}", env!("CARGO_MANIFEST_DIR"));
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn f64s<const N: usize>(v: &Value) -> [f64; N] {
    let list: Vec<f64> = v
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    list.try_into().unwrap()
}

fn f32s(v: &Value) -> [f32; 4] {
    // Each number is an f32 printed as an f64, so the cast is exact.
    f64s::<4>(v).map(|x| x as f32)
}

fn config_of(trace: &Value) -> CartPoleConfig {
    CartPoleConfig {
        integrator: match trace["integrator"].as_str().unwrap() {
            "euler" => Integrator::Euler,
            _ => Integrator::SemiImplicitEuler,
        },
        sutton_barto_reward: trace["sutton_barto_reward"].as_bool().unwrap(),
        ..CartPoleConfig::default()
    }
}

#[test]
fn traces_match_gymnasium_bit_for_bit() {
    let traces = golden("cartpole_traces.json");
    let mut checked = 0;
    let mut exact_states = 0;
    for trace in traces.as_array().unwrap() {
        let mut env = CartPole::new(config_of(trace));
        env.set_state(f64s(&trace["state"]));
        let actions = trace["actions"].as_str().unwrap();
        for (step, action) in trace["steps"]
            .as_array()
            .unwrap()
            .iter()
            .zip(actions.chars())
        {
            let push = Push::from_index(action.to_digit(10).unwrap() as usize).unwrap();
            let got = env.step(push, &mut NoDraws);
            let t = &step["t"];
            assert_eq!(
                got.observation,
                f32s(&step["obs"]),
                "obs at t={t} of {trace}"
            );
            assert_eq!(
                got.reward,
                step["reward"].as_f64().unwrap(),
                "reward at t={t}"
            );
            assert_eq!(
                got.terminated,
                step["terminated"].as_bool().unwrap(),
                "t={t}"
            );
            assert!(!got.truncated, "the environment itself never truncates");
            let want: [f64; 4] = f64s(&step["state"]);
            for (g, w) in env.state().iter().zip(want) {
                assert!((g - w).abs() <= 1e-12, "state at t={t}: {g} vs {w}");
            }
            exact_states += usize::from(env.state() == want);
            checked += 1;
        }
    }
    assert!(checked >= 1405, "only {checked} steps checked");
    // libm's `cos` is 1 ulp off glibc's (NumPy's) on a few angles (0.05782132672340701 is one),
    // so a few states differ in the last bit; every f32 observation is still exact.
    assert!(
        exact_states * 100 >= checked * 95,
        "{exact_states} of {checked} states exact"
    );
}

#[test]
fn post_termination_rewards_follow_gymnasium() {
    let mut env = CartPole::default();
    env.set_state([0.0, 0.0, 0.2, 0.5]);
    let rewards: Vec<f64> = (0..4)
        .map(|_| env.step(Push::Right, &mut NoDraws).reward)
        .collect();
    // 0.2 + 0.02 * 0.5 > 12°: the first step terminates, later ones give 0.
    assert_eq!(rewards, [1.0, 0.0, 0.0, 0.0]);
    assert_eq!(env.steps_beyond_terminated(), Some(3));
    let mut sb = CartPole::new(CartPoleConfig {
        sutton_barto_reward: true,
        ..CartPoleConfig::default()
    });
    sb.set_state([0.0, 0.0, 0.2, 0.5]);
    let rewards: Vec<f64> = (0..4)
        .map(|_| sb.step(Push::Right, &mut NoDraws).reward)
        .collect();
    assert_eq!(rewards, [-1.0, -1.0, -1.0, -1.0]);
}

#[test]
fn termination_comparisons_are_strict() {
    assert!(!CartPole::is_terminal(&[
        2.4,
        0.0,
        THETA_THRESHOLD_RADIANS,
        0.0
    ]));
    assert!(!CartPole::is_terminal(&[
        -2.4,
        0.0,
        -THETA_THRESHOLD_RADIANS,
        0.0
    ]));
    assert!(CartPole::is_terminal(&[2.4000000000000004, 0.0, 0.0, 0.0]));
    assert!(CartPole::is_terminal(&[
        0.0,
        0.0,
        -0.20943951023931957,
        0.0
    ]));
    assert_eq!(THETA_THRESHOLD_RADIANS, 0.20943951023931953);
}

#[test]
fn bad_actions_and_bounds_are_typed_errors() {
    assert_eq!(Push::try_from(1), Ok(Push::Right));
    assert_eq!(
        Push::from_index(2),
        Err(CartPoleError::InvalidAction { index: 2 })
    );
    assert!(ResetBounds::new(0.1, -0.1).is_err());
    assert!(ResetBounds::new(f64::NAN, 0.1).is_err());
    let err = ResetBounds::new(1.0, 0.0).unwrap_err();
    assert!(err.to_string().contains("low <= high"), "{err}");
    assert_eq!(ResetBounds::new(-0.1, 0.1).unwrap().high, 0.1);
}

#[test]
fn seeded_resets_match_gymnasium() {
    use icepole::rng::Pcg64;
    use rand_core::SeedableRng;
    let resets = golden("cartpole_resets.json");
    for case in resets.as_array().unwrap() {
        let seed = case["seed"].as_u64().unwrap();
        let bounds = ResetBounds::new(
            case["low"].as_f64().unwrap(),
            case["high"].as_f64().unwrap(),
        )
        .unwrap();
        let mut env = CartPole::new(CartPoleConfig {
            reset_bounds: bounds,
            ..CartPoleConfig::default()
        });
        let mut rng = Pcg64::seed_from_u64(seed);
        assert_eq!(env.reset(&mut rng), f32s(&case["obs"]), "seed {seed}");
        assert_eq!(
            env.state(),
            f64s::<4>(&case["state"]),
            "seed {seed}: the state is exact"
        );
        assert_eq!(
            env.reset(&mut rng),
            f32s(&case["next_obs"]),
            "seed {seed}: the generator continues"
        );
    }
    // Gymnasium's docstring: seed 123 with bounds ±0.1.
    let mut env = CartPole::new(CartPoleConfig {
        reset_bounds: ResetBounds::new(-0.1, 0.1).unwrap(),
        ..CartPoleConfig::default()
    });
    let obs = env.reset(&mut Pcg64::seed_from_u64(123));
    // The docstring prints 8 significant digits.
    let doc = [0.03647037, -0.0892358, -0.05592803, -0.06312564];
    assert!(
        obs.iter()
            .zip(doc)
            .all(|(o, d): (&f32, f64)| (f64::from(*o) - d).abs() < 5e-9),
        "{obs:?}"
    );
    // The default ±0.05 gives exactly half, from the same draws.
    let half = CartPole::default().reset(&mut Pcg64::seed_from_u64(123));
    assert_eq!(half, obs.map(|v| v / 2.0));
}

#[test]
fn v0_and_v1_truncate_at_200_and_500() {
    use icepole::env::space::{Space, Spaces};
    let traces = golden("cartpole_traces.json");
    for trace in traces
        .as_array()
        .unwrap()
        .iter()
        .filter(|t| t["steps"].as_array().unwrap().len() >= 200)
    {
        let mut env = if trace["env_id"] == "CartPole-v0" {
            CartPole::v0()
        } else {
            CartPole::v1()
        };
        env.inner_mut().set_state(f64s(&trace["state"]));
        let steps = trace["steps"].as_array().unwrap();
        for (step, action) in steps.iter().zip(trace["actions"].as_str().unwrap().chars()) {
            let push = if action == '1' {
                Push::Right
            } else {
                Push::Left
            };
            let got = env.step(push, &mut NoDraws);
            assert_eq!(
                got.truncated,
                step["truncated"].as_bool().unwrap(),
                "t={}",
                step["t"]
            );
            assert_eq!(got.observation, f32s(&step["obs"]));
        }
        assert_eq!(env.elapsed_steps(), env.max_episode_steps());
    }
    assert_eq!(CartPole::v0().max_episode_steps(), 200);
    assert_eq!(CartPole::v1().max_episode_steps(), 500);
    let env = CartPole::default();
    assert_eq!(env.action_space().to_string(), "Discrete(2)");
    match env.observation_space() {
        Space::Box(b) => {
            assert_eq!(b.high()[0], 4.8f32 as f64);
            assert_eq!(b.high()[2], 0.41887903f32 as f64);
            assert!(b.high()[1].is_infinite() && b.low()[3] == f64::NEG_INFINITY);
        }
        other => panic!("{other:?}"),
    }
}
