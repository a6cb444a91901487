//! FrozenLake in Python: the environment as `gymnasium.make` builds it for a map, and the
//! FrozenLake lesson's random agent.

use icepole::env::frozen_lake::Map;

use super::script::quoted;
pub use super::script::{python_bool, python_number};
use crate::frozen_lake::LakePlay;

/// The `gym.make(...)` call for `map`: `FrozenLake8x8-v1` for the 8x8 map (its 200-step
/// limit), `FrozenLake-v1` with the rows as `desc` otherwise (100 steps), as icepole's
/// `FrozenLake::with_time_limit` does.
pub fn make_env(map: &Map, slippery: bool) -> String {
    let slippery = if slippery { "True" } else { "False" };
    if *map == Map::eight_by_eight() {
        return format!("gym.make(\"FrozenLake8x8-v1\", is_slippery={slippery})");
    }
    let rows: Vec<String> = map.to_string().split(',').map(quoted).collect();
    format!(
        "gym.make(\"FrozenLake-v1\", desc=[{}], is_slippery={slippery})",
        rows.join(", ")
    )
}

/// The values of the random agent's template (`python/frozen_lake.py`) for `episodes`
/// episodes from a fresh Reset with `seed`.
pub fn values(
    map: &Map,
    slippery: bool,
    seed: u64,
    episodes: usize,
) -> Vec<(&'static str, String)> {
    vec![
        ("MAP", map.to_string()),
        ("SLIPPERY", python_bool(slippery).to_string()),
        ("SEED", seed.to_string()),
        ("EPISODES", episodes.to_string()),
        ("MAKE_ENV", make_env(map, slippery)),
    ]
}

/// What the random agent's script prints, from the page's own model ([`LakePlay`]) playing
/// the same episodes: one line per step.
pub fn random_agent_output(map: &Map, slippery: bool, seed: u64, episodes: usize) -> String {
    let mut play = LakePlay::new(map.clone(), slippery, seed);
    let mut out = String::new();
    let mut episode = 0;
    while episode < episodes {
        play.step_random();
        if let (Some(action), Some((obs, reward, terminated, truncated))) =
            (play.intended, play.last_step)
        {
            out.push_str(&format!(
                "episode {episode}: action {} -> obs {obs}, reward {}, terminated {}, truncated {}\n",
                action as usize,
                python_number(reward),
                python_bool(terminated),
                python_bool(truncated),
            ));
        }
        if play.ending.is_some() {
            episode += 1;
            if episode < episodes {
                // The page's next press starts the next episode.
                play.step_random();
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::python::script::{Script, Tag};
    use crate::python::templates::FROZEN_LAKE;

    #[test]
    fn the_template_fills_and_lights_the_step() {
        let script =
            Script::fill(FROZEN_LAKE.text, &values(&Map::four_by_four(), true, 3, 5)).unwrap();
        assert!(script.text().contains("SEED = 3\nEPISODES = 5\n"));
        assert!(
            script.lines[script.line_of(Tag::Step).unwrap()]
                .text
                .contains("env.step(action)")
        );
    }

    #[test]
    fn the_output_has_one_line_per_step_and_ends_each_episode() {
        let out = random_agent_output(&Map::four_by_four(), true, 3, 4);
        let last = out.lines().last().unwrap();
        assert!(last.starts_with("episode 3: "), "{last}");
        assert!(last.contains("terminated True") || last.contains("truncated True"));
        assert_eq!(
            out.lines()
                .filter(|l| l.contains("terminated True") || l.contains("truncated True"))
                .count(),
            4
        );
    }

    #[test]
    fn the_8x8_map_gets_its_own_registration_and_others_their_rows() {
        assert_eq!(
            make_env(&Map::eight_by_eight(), true),
            "gym.make(\"FrozenLake8x8-v1\", is_slippery=True)"
        );
        assert_eq!(
            make_env(&Map::four_by_four(), false),
            "gym.make(\"FrozenLake-v1\", desc=[\"SFFF\", \"FHFH\", \"FFFH\", \"HFFG\"], is_slippery=False)"
        );
    }
}
