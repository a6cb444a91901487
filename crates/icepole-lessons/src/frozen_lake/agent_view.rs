//! The lake as the agent meets it: no picture, only the number of the state it is in, the
//! reward of its last step, and four actions numbered 0 to 3 whose meanings it does not know.
//! Here the meanings are shuffled by the seed, so a learner playing this view is as ignorant
//! as the agent: which number walks where, and where the holes and the goal are, can only be
//! found out by trying.

use core::num::NonZeroU64;

use icepole::env::frozen_lake::Direction;
use icepole::rng::{Pcg64, integers};
use rand_core::SeedableRng;

use super::play::LakePlay;

/// Four action numbers standing for the lake's moves in a shuffled order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ShuffledActions {
    meanings: [Direction; 4],
}

impl ShuffledActions {
    /// The shuffle for `seed` (a Fisher-Yates shuffle on a generator of its own, so the
    /// session's episodes are not changed by it).
    pub fn from_seed(seed: u64) -> ShuffledActions {
        // Mixed with a constant (the golden ratio in 64 bits) so it is not the episodes' stream.
        let mut rng = Pcg64::seed_from_u64(seed ^ 0x9e37_79b9_7f4a_7c15);
        let mut meanings = Direction::ALL;
        for i in (1..4).rev() {
            let n = NonZeroU64::new(i as u64 + 1).unwrap_or(NonZeroU64::MIN);
            let j = integers(&mut rng, n) as usize;
            meanings.swap(i, j);
        }
        ShuffledActions { meanings }
    }

    /// The move that action number `k` (0 to 3) makes.
    pub fn meaning(&self, k: usize) -> Direction {
        self.meanings[k % 4]
    }

    /// The whole key, for when the learner asks to see it: "0 = Up, 1 = Left, ...".
    pub fn key(&self) -> String {
        self.meanings
            .iter()
            .enumerate()
            .map(|(k, d)| format!("{k} = {}", d.name()))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// What the agent knows after its last step, in one line per fact.
pub fn agent_readout(play: &LakePlay) -> Vec<String> {
    let state = play.lake().state();
    let mut lines = vec![format!("Observation: {state}")];
    match play.last_step {
        Some((_, reward, terminated, truncated)) => {
            lines.push(format!("Reward of the last step: {reward}"));
            lines.push(format!("terminated: {terminated}, truncated: {truncated}"));
        }
        None => lines.push("A new episode: no step taken yet".to_string()),
    }
    if play.ending.is_some() {
        lines.push("The episode is over: the next action starts a new one.".to_string());
    }
    lines.push(format!(
        "Episodes: {}, with a reward: {}",
        play.episodes, play.goals
    ));
    lines
}

#[cfg(test)]
mod tests {
    use super::*;
    use icepole::env::frozen_lake::Map;

    #[test]
    fn a_shuffle_is_a_permutation_fixed_by_its_seed() {
        let mut seen_orders = std::collections::BTreeSet::new();
        for seed in 0..40 {
            let s = ShuffledActions::from_seed(seed);
            assert_eq!(s, ShuffledActions::from_seed(seed));
            let mut names: Vec<&str> = (0..4).map(|k| s.meaning(k).name()).collect();
            seen_orders.insert(names.join(","));
            names.sort_unstable();
            assert_eq!(names, ["Down", "Left", "Right", "Up"]);
        }
        assert!(
            seen_orders.len() > 10,
            "the shuffle hardly shuffles: {seen_orders:?}"
        );
    }

    #[test]
    fn the_readout_has_numbers_only_and_follows_the_play() {
        let mut p = LakePlay::new(Map::four_by_four(), false, 0);
        assert_eq!(agent_readout(&p)[0], "Observation: 0");
        p.step(Direction::Right);
        let lines = agent_readout(&p);
        assert_eq!(lines[0], "Observation: 1");
        assert_eq!(lines[1], "Reward of the last step: 0");
        // Nothing in it names a tile.
        assert!(
            lines
                .iter()
                .all(|l| !l.contains("hole") && !l.contains("goal"))
        );
        p.step(Direction::Down); // into the hole at 5
        assert!(
            agent_readout(&p)
                .iter()
                .any(|l| l.contains("terminated: true"))
        );
    }
}
