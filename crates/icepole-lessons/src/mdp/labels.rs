//! Supervised learning against reinforcement learning, on the firm 4 x 4 lake: what each is
//! given. A supervised learner would need a label for every square, the right move (value
//! iteration's greedy action, gamma 0.9: the first move of a shortest safe path). The lake
//! gives the agent none: only the steps of its own walks, each a state, an action and a
//! reward, and the reward is 0 on every step but the one onto the goal.

use icepole::agents::RandomAgent;
use icepole::agents::value_iteration::discounted;
use icepole::env::Environment;
use icepole::env::frozen_lake::{Direction, FrozenLake, Tile};
use icepole::rng::Pcg64;
use rand_core::SeedableRng;

use crate::counted::counted;

/// The most walks [`first_goal`] tries before it gives up.
pub const MAX_WALKS: u64 = 10_000;

/// The discount of the labels' value iteration: any below 1 ranks the shortest safe paths
/// first on firm ice.
const GAMMA: f64 = 0.9;

/// The right move in each square of the firm 4 x 4 lake (`None` on the holes and the goal,
/// where nothing is chosen): the labels a supervised learner would need, from value iteration's
/// greedy policy. Ties go to the lower action number, as `argmax` picks.
pub fn labels() -> Vec<Option<Direction>> {
    let lake = FrozenLake::four_by_four(false);
    let Ok(solution) = discounted(lake.mdp(), GAMMA) else {
        return vec![None; lake.map().len()];
    };
    lake.map()
        .tiles()
        .iter()
        .zip(&solution.policy)
        .map(|(tile, &a)| {
            let chooses = !matches!(tile, Tile::Hole | Tile::Goal);
            chooses.then(|| Direction::try_from(a).ok()).flatten()
        })
        .collect()
}

/// One step of a walk, as the agent gets it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Experience {
    /// Where it was.
    pub state: usize,
    /// What it did.
    pub action: Direction,
    /// What the lake paid.
    pub reward: f64,
    /// Where it landed.
    pub next: usize,
}

/// How a walk ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WalkEnd {
    /// On the goal: the one reward of 1.
    Goal,
    /// In a hole.
    Hole,
    /// At the 100-step limit.
    OutOfTime,
}

/// A random walk on the firm 4 x 4 lake, as `env.reset(seed=seed)` then
/// `env.action_space.sample()` would play it (one generator for both, as the lesson's random
/// agent uses it).
#[derive(Debug, Clone, PartialEq)]
pub struct LabelWalk {
    /// The seed it was played from.
    pub seed: u64,
    /// Every step.
    pub steps: Vec<Experience>,
    /// How it ended.
    pub end: WalkEnd,
}

impl LabelWalk {
    /// The walk from `seed`.
    pub fn play(seed: u64) -> LabelWalk {
        let mut env = FrozenLake::four_by_four(false).with_time_limit();
        let mut rng = Pcg64::seed_from_u64(seed);
        let mut state = env.reset(&mut rng);
        let mut steps = Vec::new();
        loop {
            let Some(action) = RandomAgent.act(&env, &mut rng) else {
                return LabelWalk {
                    seed,
                    steps,
                    end: WalkEnd::OutOfTime,
                };
            };
            let step = env.step(action, &mut rng);
            steps.push(Experience {
                state,
                action,
                reward: step.reward,
                next: step.observation,
            });
            state = step.observation;
            let end = if step.terminated && step.reward > 0.0 {
                Some(WalkEnd::Goal)
            } else if step.terminated {
                Some(WalkEnd::Hole)
            } else if step.truncated {
                Some(WalkEnd::OutOfTime)
            } else {
                None
            };
            if let Some(end) = end {
                return LabelWalk { seed, steps, end };
            }
        }
    }

    /// The rewards that were not 0.
    pub fn paid_steps(&self) -> usize {
        self.steps.iter().filter(|s| s.reward != 0.0).count()
    }

    /// What the walk told the agent, in a sentence.
    pub fn summary(&self) -> String {
        let n = self.steps.len();
        let moves = counted(n as u64, "move");
        match self.end {
            WalkEnd::Goal => format!(
                "Seed {}: {moves}, and the last one, onto the goal, paid 1; the {} before it \
                 paid 0. The 1 does not say which of them were right.",
                self.seed,
                n - 1
            ),
            WalkEnd::Hole => format!(
                "Seed {}: {moves}, every reward 0, then a hole. Nothing says which move was \
                 the mistake, or that any of the others was good.",
                self.seed
            ),
            WalkEnd::OutOfTime => format!(
                "Seed {}: {moves}, every reward 0, until the 100-step limit.",
                self.seed
            ),
        }
    }
}

/// The first walk from `seed` on (seeds `seed`, `seed + 1`, ...) that reaches the goal, and
/// how many walks that took; `None` after [`MAX_WALKS`].
pub fn first_goal(seed: u64) -> Option<(LabelWalk, u64)> {
    (0..MAX_WALKS).find_map(|i| {
        let walk = LabelWalk::play(seed.wrapping_add(i));
        (walk.end == WalkEnd::Goal).then_some((walk, i + 1))
    })
}

#[cfg(test)]
mod tests {
    use icepole::agents::RandomAgent;
    use icepole::env::Environment;

    use super::*;

    #[test]
    fn the_labels_lead_from_the_start_to_the_goal_in_six_moves() {
        let labels = labels();
        assert_eq!(labels.len(), 16);
        // Holes (5, 7, 11, 12) and the goal (15) choose nothing; every other square does.
        for (s, label) in labels.iter().enumerate() {
            assert_eq!(label.is_none(), [5, 7, 11, 12, 15].contains(&s), "{s}");
        }
        // Following the labels from the start on firm ice reaches the goal by a shortest path.
        let (mut row, mut col, mut moves) = (0, 0, 0);
        while row * 4 + col != 15 {
            let d = labels[row * 4 + col].expect("a label on the path");
            (row, col) = d.apply(row, col, 4, 4);
            moves += 1;
            assert!(moves <= 6, "a shortest path is six moves");
        }
        assert_eq!(moves, 6);
        // From 14, the goal is one step Right.
        assert_eq!(labels[14], Some(Direction::Right));
    }

    /// The walk is the random agent's episode: the same steps, the same sum.
    #[test]
    fn a_walk_is_the_random_agents_episode() {
        for seed in 0..50 {
            let walk = LabelWalk::play(seed);
            let mut env = FrozenLake::four_by_four(false).with_time_limit();
            let mut rng = Pcg64::seed_from_u64(seed);
            env.reset(&mut rng);
            let (length, total) = RandomAgent.run_episode(&mut env, &mut rng);
            assert_eq!(walk.steps.len(), length, "seed {seed}");
            let sum: f64 = walk.steps.iter().map(|s| s.reward).sum();
            assert_eq!(sum, total);
            assert_eq!(walk.paid_steps(), usize::from(walk.end == WalkEnd::Goal));
            for w in walk.steps.windows(2) {
                assert_eq!(w[0].next, w[1].state);
            }
            assert_eq!(walk.steps[0].state, 0);
        }
    }

    #[test]
    fn the_first_goal_is_found_and_its_sentence_counts_the_zeros() {
        let (walk, tries) = first_goal(0).expect("a random walk finds the goal in time");
        assert_eq!(walk.end, WalkEnd::Goal);
        assert!(tries >= 1);
        assert_eq!(walk.seed, tries - 1);
        for earlier in 0..walk.seed {
            assert_ne!(LabelWalk::play(earlier).end, WalkEnd::Goal);
        }
        let n = walk.steps.len();
        assert!(walk.summary().contains(&format!("{n} moves")));
        assert!(
            walk.summary()
                .contains(&format!("the {} before it paid 0", n - 1))
        );
        assert_eq!(
            walk.steps.last().map(|s| (s.next, s.reward)),
            Some((15, 1.0))
        );
    }
}
