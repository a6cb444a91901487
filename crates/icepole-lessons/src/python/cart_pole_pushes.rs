//! The CartPole lesson's pushes in Python: the episode on the page replayed in Gymnasium, from
//! the seed's generator reset as often as the page reset it, then every push of the episode
//! (the learner's or the random agent's), each step printed as the readout shows it.

use icepole::agents::dqn::PythonFloat;
use icepole::env::cart_pole::Push;

use super::script::{Tag, python_bool};
use crate::cart_pole::sim::{CartPoleSim, Ending};

/// The values of the pushes' template (`python/cart_pole_pushes.py`) for the episode `sim` is
/// playing, its generator seeded with `seed`.
pub fn values(sim: &CartPoleSim, seed: u64) -> Vec<(&'static str, String)> {
    let pushes: Vec<String> = sim
        .pushes()
        .iter()
        .map(|&p| (p as usize).to_string())
        .collect();
    vec![
        ("SEED", seed.to_string()),
        ("EPISODE", sim.episode().to_string()),
        ("STEPS", pushes.len().to_string()),
        ("PUSHES", format!("[{}]", pushes.join(", "))),
    ]
}

/// An observation as the script prints it: each `float32` as the Python float it widens to.
fn observation(obs: [f32; 4]) -> String {
    let numbers: Vec<String> = obs
        .iter()
        .map(|&x| PythonFloat(f64::from(x)).to_string())
        .collect();
    format!("[{}]", numbers.join(", "))
}

/// What the pushes' script prints for episode `episode` of `seed` pushed with `pushes`, from
/// the page's own model ([`CartPoleSim`]) playing them.
pub fn output(seed: u64, episode: usize, pushes: &[Push]) -> String {
    let mut sim = CartPoleSim::new(seed);
    // The page's earlier episodes: who pushed in them does not change the resets.
    while sim.episode() < episode {
        if sim.ending() == Ending::Running {
            sim.push(Push::Left);
        } else {
            sim.reset();
        }
    }
    let mut out = format!("reset: obs {}\n", observation(sim.observation()));
    for &push in pushes {
        let ending = sim.push(push);
        out.push_str(&format!(
            "step({}): obs {}, reward 1.0, terminated {}, truncated {}\n",
            push as usize,
            observation(sim.observation()),
            python_bool(ending == Ending::Terminated),
            python_bool(ending == Ending::Truncated),
        ));
        if ending != Ending::Running {
            out.push_str("The episode is over: the page's next push starts a new one.\n");
        }
    }
    out
}

/// The line a CartPole panel lights for `sim` and the values it shows: after a push, the step
/// with the action and what `env.step` returned (the observation to three decimals); before
/// the episode's first push, the reset.
pub fn live(sim: &CartPoleSim) -> (Option<Tag>, Vec<(String, String)>) {
    let Some(push) = sim.last_push() else {
        return (Some(Tag::Reset), Vec::new());
    };
    let o = sim.observation();
    let ending = sim.ending();
    let values = vec![
        ("action".to_string(), (push as usize).to_string()),
        (
            "obs".to_string(),
            // As f64: one float formatter in the bundle, not two.
            format!(
                "[{:.3}, {:.3}, {:.3}, {:.3}]",
                f64::from(o[0]),
                f64::from(o[1]),
                f64::from(o[2]),
                f64::from(o[3])
            ),
        ),
        ("reward".to_string(), "1.0".to_string()),
        (
            "terminated".to_string(),
            python_bool(ending == Ending::Terminated).to_string(),
        ),
        (
            "truncated".to_string(),
            python_bool(ending == Ending::Truncated).to_string(),
        ),
    ];
    (Some(Tag::Step), values)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::python::script::Script;
    use crate::python::templates::CART_POLE_PUSHES;

    #[test]
    fn the_script_names_the_episode_and_its_pushes() {
        let mut sim = CartPoleSim::new(7);
        sim.run_random_episodes(2);
        sim.push(Push::Right);
        sim.push(Push::Left);
        let script = Script::fill(CART_POLE_PUSHES.text, &values(&sim, 7)).unwrap();
        let text = script.text();
        assert!(
            text.contains("SEED = 7\nEPISODE = 2\nPUSHES = [1, 0]"),
            "{text}"
        );
        assert!(text.contains("episode 2 of the seed (counted from 0), 2 pushes so far"));
        let step = script.line_of(Tag::Step).unwrap();
        assert!(script.lines[step].text.contains("env.step(action)"));
        assert!(
            script.lines[script.line_of(Tag::Reset).unwrap()]
                .text
                .contains("reset(seed=SEED)")
        );
    }

    #[test]
    fn the_output_replays_the_pages_episode_to_its_end() {
        let mut sim = CartPoleSim::new(3);
        sim.run_random_episodes(1);
        while sim.push(Push::Right) == Ending::Running {}
        let out = output(3, sim.episode(), sim.pushes());
        let lines: Vec<&str> = out.lines().collect();
        assert_eq!(lines.len(), sim.pushes().len() + 2, "{out}");
        assert!(lines[0].starts_with("reset: obs ["));
        let last = lines[lines.len() - 2];
        assert!(last.ends_with("terminated True, truncated False"), "{last}");
        assert!(last.contains(&observation(sim.observation())));
    }

    #[test]
    fn the_panel_lights_the_reset_then_each_step_with_what_it_returned() {
        let mut sim = CartPoleSim::new(1);
        assert_eq!(live(&sim), (Some(Tag::Reset), Vec::new()));
        sim.push(Push::Right);
        let (tag, values) = live(&sim);
        assert_eq!(tag, Some(Tag::Step));
        assert_eq!(values[0], ("action".into(), "1".into()));
        assert_eq!(values[3], ("terminated".into(), "False".into()));
    }
}
