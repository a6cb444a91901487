//! A FrozenLake session for the play-it-yourself widget: the environment (with Gymnasium's
//! time limit), its seeded RNG, and what happened so far. Pure logic on the core's API; the
//! component only draws it and feeds it key presses and random-agent ticks.

use core::num::NonZeroU64;

use icepole::env::Environment;
use icepole::env::frozen_lake::{Direction, FrozenLake, Map};
use icepole::env::time_limit::TimeLimit;
use icepole::rng::{Pcg64, integers};
use rand_core::SeedableRng;

use super::gym_calls::{GymCall, GymLog};
use crate::grid_picture::GridPicture;

/// The arrow key's move, if the key (a `KeyboardEvent.key` name) is an arrow.
pub fn key_direction(key: &str) -> Option<Direction> {
    match key {
        "ArrowLeft" => Some(Direction::Left),
        "ArrowDown" => Some(Direction::Down),
        "ArrowRight" => Some(Direction::Right),
        "ArrowUp" => Some(Direction::Up),
        _ => None,
    }
}

/// How the last episode ended, if it has.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ending {
    /// Reached the goal (reward 1).
    Goal,
    /// Fell into a hole.
    Hole,
    /// Ran out of steps (the time limit).
    TimeUp,
}

/// One FrozenLake session.
#[derive(Debug, Clone)]
pub struct LakePlay {
    env: TimeLimit<FrozenLake>,
    rng: Pcg64,
    /// Steps taken in this episode.
    pub steps: usize,
    /// How this episode ended, `None` while it runs.
    pub ending: Option<Ending>,
    /// Episodes finished since the session started.
    pub episodes: u32,
    /// Episodes that reached the goal.
    pub goals: u32,
    /// The move asked for on the last step.
    pub intended: Option<Direction>,
    /// The move the ice made on the last step.
    pub executed: Option<Direction>,
    /// What the last step returned: `(observation, reward, terminated, truncated)`, as
    /// `env.step` gives them (none since the episode began).
    pub last_step: Option<(usize, f64, bool, bool)>,
    /// The newest calls to the environment, as Python would write them.
    pub calls: GymLog,
}

impl LakePlay {
    /// A session on `map`, its RNG seeded with `seed`, at the start of the first episode.
    pub fn new(map: Map, slippery: bool, seed: u64) -> LakePlay {
        let mut env = FrozenLake::new(map, slippery).with_time_limit();
        let mut rng = Pcg64::seed_from_u64(seed);
        let observation = env.reset(&mut rng);
        let mut calls = GymLog::default();
        calls.push(GymCall::Reset {
            seed: Some(seed),
            observation,
        });
        LakePlay {
            env,
            rng,
            steps: 0,
            ending: None,
            episodes: 0,
            goals: 0,
            intended: None,
            executed: None,
            last_step: None,
            calls,
        }
    }

    /// The environment, for drawing.
    pub fn lake(&self) -> &FrozenLake {
        self.env.inner()
    }

    /// Starts a new episode (the RNG carries on, so episodes differ).
    pub fn new_episode(&mut self) {
        let observation = self.env.reset(&mut self.rng);
        self.calls.push(GymCall::Reset {
            seed: None,
            observation,
        });
        self.steps = 0;
        self.ending = None;
        self.intended = None;
        self.executed = None;
        self.last_step = None;
    }

    /// Takes `action`; after an episode ended, the first call starts the next one instead.
    pub fn step(&mut self, action: Direction) {
        if self.ending.is_some() {
            self.new_episode();
            return;
        }
        let step = self.env.step(action, &mut self.rng);
        self.steps += 1;
        self.intended = Some(action);
        self.executed = self.lake().last_move();
        self.last_step = Some((
            step.observation,
            step.reward,
            step.terminated,
            step.truncated,
        ));
        self.calls.push(GymCall::Step {
            action,
            observation: step.observation,
            reward: step.reward,
            terminated: step.terminated,
            truncated: step.truncated,
            probability: self.lake().last_probability(),
        });
        let ending = match (step.terminated, step.reward > 0.0, step.truncated) {
            (true, true, _) => Some(Ending::Goal),
            (true, false, _) => Some(Ending::Hole),
            (false, _, true) => Some(Ending::TimeUp),
            _ => None,
        };
        if let Some(e) = ending {
            self.ending = Some(e);
            self.episodes += 1;
            self.goals += u32::from(e == Ending::Goal);
        }
    }

    /// One step of the random agent: a uniform action from the session's RNG, as
    /// `env.action_space.sample()` draws it. After an episode ended, it starts the next one
    /// instead, drawing nothing for an action (a script that resets after `done` makes the
    /// same draws).
    pub fn step_random(&mut self) {
        if self.ending.is_some() {
            self.new_episode();
            return;
        }
        let n = NonZeroU64::new(4).unwrap_or(NonZeroU64::MIN);
        let index = integers(&mut self.rng, n) as usize;
        self.step(Direction::ALL[index % 4]);
    }

    /// What the canvas shows: the lake, the agent and the last move.
    pub fn picture(&self) -> GridPicture {
        GridPicture {
            agent: Some(self.lake().state()),
            intended: self.intended,
            executed: self.executed,
            ..GridPicture::of(self.lake().map())
        }
    }

    /// A sentence for screen readers and the status line.
    pub fn describe(&self) -> String {
        let moved = match (self.intended, self.executed) {
            (None, _) => "Ready: the agent stands on S.".to_string(),
            (Some(i), Some(e)) if i != e => {
                format!("Asked {}, but the ice slid it {}.", i.name(), e.name())
            }
            (Some(i), _) => format!("Moved {}.", i.name()),
        };
        let end = match self.ending {
            Some(Ending::Goal) => " Reached the goal: reward 1.",
            Some(Ending::Hole) => " Fell into a hole: the episode is over, reward 0.",
            Some(Ending::TimeUp) => " Out of time: the episode was cut short.",
            None => "",
        };
        format!("Step {}. {moved}{end}", self.steps)
    }

    /// The core's text render split around the agent's cell: `(before, agent, after)`.
    pub fn text_render(&self) -> (String, String, String) {
        let text = self.lake().render_ansi();
        let (before, rest) = text.split_once("\x1b[41m").unwrap_or((&text, ""));
        let (agent, after) = rest.split_once("\x1b[0m").unwrap_or((rest, ""));
        (before.to_string(), agent.to_string(), after.to_string())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn deterministic_moves_and_the_goal() {
        let mut p = LakePlay::new(Map::four_by_four(), false, 1);
        for d in [
            Direction::Down,
            Direction::Down,
            Direction::Right,
            Direction::Right,
        ] {
            p.step(d);
        }
        assert_eq!(p.lake().state(), 10);
        p.step(Direction::Down);
        p.step(Direction::Right);
        assert_eq!(p.ending, Some(Ending::Goal));
        assert_eq!((p.episodes, p.goals), (1, 1));
        p.step(Direction::Left); // starts the next episode
        assert_eq!((p.lake().state(), p.ending), (0, None));
    }

    #[test]
    fn a_hole_ends_the_episode_and_the_render_marks_the_agent() {
        let mut p = LakePlay::new(Map::four_by_four(), false, 1);
        p.step(Direction::Down);
        p.step(Direction::Right);
        assert_eq!(p.ending, Some(Ending::Hole));
        assert_eq!(p.text_render().1, "H");
        assert!(p.describe().contains("hole"));
    }

    #[test]
    fn every_reset_and_step_is_logged_as_gymnasium_returns_it() {
        let mut p = LakePlay::new(Map::four_by_four(), true, 7);
        for _ in 0..3 {
            p.step(Direction::Right);
        }
        let lines: Vec<String> = p.calls.calls().map(|c| c.gymnasium().call).collect();
        assert_eq!(lines[0], "env.reset(seed=7)");
        assert!(lines[1..].iter().all(|l| l == "env.step(2)  # Right"));
        // Each step's probability is the drawn outcome's: 1/3 for the intended move,
        // (1 - 1/3) / 2 for a slip, and 1 on firm ice.
        let slip = (1.0 - 1.0 / 3.0) / 2.0;
        for call in p.calls.calls().skip(1) {
            let GymCall::Step { probability, .. } = *call else {
                panic!("a step")
            };
            assert!(
                probability == 1.0 / 3.0 || probability == slip,
                "{probability}"
            );
        }
        let mut firm = LakePlay::new(Map::four_by_four(), false, 7);
        firm.step(Direction::Right);
        assert!(
            firm.calls
                .calls()
                .last()
                .unwrap()
                .gymnasium()
                .result
                .ends_with("{'prob': 1.0})")
        );
    }
}
