//! The CartPole lesson's random agent in Python: CartPole-v0, its resets
//! drawn from the generator `env.reset(seed=...)` creates, the agent's pushes from a second
//! one seeded with the next seed, as icepole's lesson draws them.

use crate::cart_pole::sim::CartPoleSim;

/// The values of the random agent's template (`python/cart_pole.py`) for its first
/// `episodes` episodes with `seed`.
pub fn values(seed: u64, episodes: usize) -> Vec<(&'static str, String)> {
    vec![
        ("SEED", seed.to_string()),
        ("EPISODES", episodes.to_string()),
    ]
}

/// What the random agent's script prints, from the page's own model playing the same episodes.
pub fn random_agent_output(seed: u64, episodes: usize) -> String {
    let mut sim = CartPoleSim::new(seed);
    sim.run_random_episodes(episodes);
    let lengths: Vec<String> = sim.lengths().iter().map(ToString::to_string).collect();
    format!("Episode lengths: [{}]\n", lengths.join(", "))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::python::script::Script;
    use crate::python::templates::CART_POLE;

    #[test]
    fn the_output_lists_each_episode_and_the_script_seeds_both_generators() {
        let out = random_agent_output(5, 3);
        assert_eq!(out.matches(", ").count(), 2, "{out}");
        let text = Script::fill(CART_POLE.text, &values(5, 3)).unwrap().text();
        assert!(text.contains("SEED = 5\nEPISODES = 3\n"));
        assert!(text.contains("default_rng((SEED + 1) % 2**64)"));
    }
}
