//! What the Q-learning lesson shows of its [`Lab`]: the lake with the table on it, the return
//! curve's data, the goal counts per tenth of the run, the last update worked out in words,
//! and the status line. Everything the page prints is built here, where it is tested.

use icepole::agents::{QUpdate, RewardsLine};
use icepole::env::frozen_lake::{Direction, Map, Tile};

use super::lab::Lab;
use super::optimum::Optimum;
use crate::grid_picture::GridPicture;
use crate::stats::{WINDOW, moving_average};

/// How many parts the goal counts cut a run into (the lesson's ten buckets).
pub const TENTHS: usize = 10;

/// Everything the lesson's widgets show.
#[derive(Debug, Clone, PartialEq)]
pub struct QLearningView {
    /// The lake with the table, the agent and the cell last updated.
    pub picture: GridPicture,
    /// Each finished episode's discounted return.
    pub returns: Vec<f64>,
    /// Finished episodes over planned ones, in `[0, 1]`.
    pub progress: f64,
    /// The last update, while the live run is on screen.
    pub update: Option<QUpdate>,
    /// Why these settings cannot be trained, if they cannot.
    pub error: Option<String>,
    /// Value iteration's optimal expected discounted return from the start, once found.
    pub optimum: Option<f64>,
    /// The optimum line's legend (it says when the value is only an estimate).
    pub optimum_legend: Option<String>,
    /// Why there is no optimum line, when there cannot be one.
    pub no_optimum: Option<String>,
    /// Episodes per tenth of the planned run.
    pub bucket: usize,
    /// Goals reached in each tenth so far.
    pub counts: Vec<usize>,
    /// Where a table on screen without a run came from.
    pub origin: Option<String>,
    /// Episodes planned for the run.
    pub planned: usize,
}

/// Goals (positive returns) in each of `parts` equal parts of a run of `planned` episodes, of
/// which `returns` have finished. Once the run is over this is the lesson's
/// [`bucket_goal_counts`](icepole::agents::bucket_goal_counts).
pub fn goal_counts(returns: &[f64], planned: usize, parts: usize) -> Vec<usize> {
    let size = (planned / parts.max(1)).max(1);
    (0..parts)
        .map(|k| {
            let end = ((k + 1) * size).min(returns.len());
            let start = (k * size).min(end);
            returns[start..end].iter().filter(|r| **r > 0.0).count()
        })
        .collect()
}

impl QLearningView {
    /// The view of `lab` on `map` with `planned` episodes.
    pub fn of(lab: &Lab, map: &Map, planned: usize) -> QLearningView {
        let mut picture = GridPicture::of(map);
        let bucket = (planned / TENTHS).max(1);
        let origin = lab.snapshot.as_ref().map(|s| s.origin.clone());
        // The run on screen: the page's own, or the fast mode's while a worker is ahead (none
        // when the settings were rejected).
        let Some(shown) = lab.shown() else {
            return QLearningView::rejected(lab, picture, bucket, origin, planned);
        };
        let (q, returns) = match &lab.snapshot {
            Some(s) => (s.q.values().to_vec(), s.returns.clone()),
            None => (shown.q.values().to_vec(), shown.returns.to_vec()),
        };
        let live = lab.snapshot.is_none();
        let update = shown.update.filter(|_| live);
        picture.agent = live
            .then(|| shown.agent.or(update.map(|u| u.next_state)))
            .flatten();
        picture.q = Some(q);
        picture.updated = update.map(|u| (u.state, u.action));
        let counts = goal_counts(&returns, planned, TENTHS);
        let optimum = lab.optimum();
        QLearningView {
            picture,
            progress: shown.progress,
            update,
            error: None,
            optimum: optimum.and_then(Optimum::value),
            optimum_legend: optimum.and_then(Optimum::legend),
            no_optimum: match optimum {
                Some(Optimum::Unavailable(why)) => Some(why.clone()),
                _ => None,
            },
            bucket,
            counts,
            returns,
            origin,
            planned,
        }
    }

    /// The view of settings the core rejected: an empty lake and the reason.
    fn rejected(
        lab: &Lab,
        picture: GridPicture,
        bucket: usize,
        origin: Option<String>,
        planned: usize,
    ) -> Self {
        QLearningView {
            picture,
            returns: Vec::new(),
            progress: 0.0,
            update: None,
            error: lab.training.as_ref().err().cloned(),
            optimum: None,
            optimum_legend: None,
            no_optimum: None,
            bucket,
            counts: vec![0; TENTHS],
            origin,
            planned,
        }
    }

    /// What the table's zeros mean, once the live run has begun: every value stays 0 until the
    /// first goal, since the goal is the only reward and the bootstrap of a zero table is 0.
    pub fn table_note(&self) -> Option<String> {
        if self.origin.is_some() || (self.returns.is_empty() && self.update.is_none()) {
            return None;
        }
        Some(match self.returns.iter().position(|r| *r > 0.0) {
            None => format!(
                "No goal yet, so every value in the table is still 0: each update writes \
                 (1 - alpha) 0 + alpha (0 + gamma 0). With all values equal, the noise alone \
                 picks the moves, and the agent wanders at random ({} episodes so far).",
                self.returns.len()
            ),
            Some(k) => format!(
                "Episode {} was the first to reach the goal. Until then every value stayed 0; \
                 the step onto G wrote the table's first non-zero value, and later visits carry \
                 it back one cell at a time, through max Q of the next cell.",
                k + 1
            ),
        })
    }

    /// The lesson's own summary line, `Rewards: [...]`, once the planned run is over.
    pub fn rewards_line(&self) -> Option<String> {
        (self.planned > 0 && self.returns.len() == self.planned)
            .then(|| RewardsLine(&self.counts).to_string())
    }

    /// The status line: episodes done, goals per tenth, the moving average and the optimum.
    pub fn summary(&self, planned: usize) -> String {
        let average = moving_average(&self.returns, WINDOW).last().copied();
        format!(
            "{} of {planned} episodes. Goals per tenth: {}.{}{}",
            self.returns.len(),
            join(&self.counts),
            average
                .map(|a| format!(" Moving average of the return: {a:.3}."))
                .unwrap_or_default(),
            self.optimum
                .map(|o| format!(" Optimum (expected discounted return): {o:.3}."))
                .unwrap_or_default(),
        )
    }

    /// The lake canvas's accessible name.
    pub fn grid_label(&self, map: &Map) -> String {
        format!(
            "Q-table on the {} by {} lake: four values per cell, arrows for the greedy action{}",
            map.rows(),
            map.cols(),
            self.update
                .map(|u| format!(", cell {} just updated", u.state))
                .unwrap_or_default()
        )
    }

    /// The goal chart's accessible name.
    pub fn counts_label(&self) -> String {
        format!(
            "Bar chart of goals reached per {} episodes: {}",
            self.bucket,
            join(&self.counts)
        )
    }
}

fn join(counts: &[usize]) -> String {
    counts
        .iter()
        .map(ToString::to_string)
        .collect::<Vec<_>>()
        .join(", ")
}

/// A cell as a learner reads it: "row 2, column 3".
pub fn cell_name(state: usize, cols: usize) -> String {
    let cols = cols.max(1);
    format!("row {}, column {}", state / cols + 1, state % cols + 1)
}

/// The last update in words: where the agent was, what it chose, where it landed and what
/// that cell is, and why the bootstrap term is what it is.
pub fn describe_update(u: &QUpdate, map: &Map) -> String {
    let cols = map.cols();
    let chosen = Direction::try_from(u.action).ok();
    let action = chosen.map_or("?", Direction::name);
    // On slippery ice the move may go sideways: say so, and where the chosen move led.
    let intended = chosen.map(|d| {
        let (r, c) = d.apply(u.state / cols, u.state % cols, map.rows(), cols);
        r * cols + c
    });
    let slipped = match intended {
        Some(i) if i != u.next_state => format!(
            " The ice slipped: {action} would have led to {}.",
            cell_name(i, cols)
        ),
        _ => String::new(),
    };
    let landed = match map.tiles().get(u.next_state) {
        Some(Tile::Hole) => " It fell into a hole: the episode is over.",
        Some(Tile::Goal) => " It reached the goal: reward 1, and the episode is over.",
        _ if u.truncated => " That was the last step the time limit allows.",
        _ => "",
    };
    let bootstrap = if u.terminated {
        " A hole or the goal is never left, so its Q-values stay 0 and max next Q is 0."
    } else {
        ""
    };
    format!(
        "Episode {}, step {}: in {} the agent chose {action} and landed on {}.{slipped}{landed}{bootstrap}",
        u.episode + 1,
        u.t + 1,
        cell_name(u.state, cols),
        cell_name(u.next_state, cols),
    )
}

#[cfg(test)]
mod tests {
    use icepole::agents::bucket_goal_counts;

    use super::*;
    use crate::settings::Settings;

    #[test]
    fn goal_counts_match_the_lessons_buckets_once_the_run_is_over() {
        let returns: Vec<f64> = (0..2000).map(|i| f64::from(i % 7 == 0)).collect();
        assert_eq!(
            goal_counts(&returns, 2000, 10),
            bucket_goal_counts(&returns, 10)
        );
        // Mid-run, the tenths keep their planned size: the first is full, the second partial.
        let partial = goal_counts(&returns[..300], 2000, 10);
        assert_eq!(partial[0], bucket_goal_counts(&returns, 10)[0]);
        assert_eq!(
            partial[1],
            returns[200..300].iter().filter(|r| **r > 0.0).count()
        );
        assert_eq!(partial[2..], [0; 8]);
    }

    #[test]
    fn the_summary_and_the_update_read_as_the_page_prints_them() {
        let s = Settings {
            slippery: false,
            seed: 1,
            ..Settings::default()
        };
        let map = Map::four_by_four();
        let mut lab = Lab::new(map.clone(), &s, None);
        lab.step();
        let view = QLearningView::of(&lab, &map, 2000);
        assert!(
            view.summary(2000)
                .starts_with("0 of 2000 episodes. Goals per tenth: 0, 0,")
        );
        let text = describe_update(&view.update.unwrap(), &map);
        assert!(
            text.starts_with("Episode 1, step 1: in row 1, column 1 the agent chose"),
            "{text}"
        );
        assert_eq!(view.picture.updated.map(|(s, _)| s), Some(0));
        assert!(view.table_note().unwrap().starts_with("No goal yet"));
        assert_eq!(view.rewards_line(), None);
    }

    #[test]
    fn the_first_goal_is_named_from_the_run_and_the_table_was_zero_before_it() {
        let s = Settings {
            slippery: false,
            seed: 3,
            episodes: 300,
            ..Settings::default()
        };
        let map = Map::four_by_four();
        let mut lab = Lab::new(map.clone(), &s, None);
        let mut first_goal = None;
        while first_goal.is_none() {
            lab.step();
            let t = lab.training.as_ref().unwrap();
            let zero = t.run.q_table().values().iter().all(|q| *q == 0.0);
            match t.run.returns().iter().position(|r| *r > 0.0) {
                Some(k) => first_goal = Some(k),
                None => assert!(zero, "a value moved before any goal"),
            }
        }
        let view = QLearningView::of(&lab, &map, 300);
        let note = view.table_note().unwrap();
        assert!(
            note.starts_with(&format!(
                "Episode {} was the first",
                first_goal.unwrap() + 1
            )),
            "{note}"
        );
        while !lab.training.as_ref().unwrap().is_finished() {
            lab.step();
        }
        let view = QLearningView::of(&lab, &map, 300);
        assert_eq!(
            view.rewards_line().unwrap(),
            RewardsLine(&bucket_goal_counts(&view.returns, 10)).to_string()
        );
    }

    #[test]
    fn a_fall_into_a_hole_is_said_and_so_is_why_max_next_q_is_zero() {
        let u = QUpdate {
            episode: 0,
            t: 1,
            state: 1,
            action: 1,
            next_state: 5,
            reward: 0.0,
            old_q: 0.0,
            max_next_q: 0.0,
            next_value: 0.0,
            next_action: None,
            new_q: 0.0,
            terminated: true,
            truncated: false,
        };
        let text = describe_update(&u, &Map::four_by_four());
        assert!(
            text.contains("landed on row 2, column 2. It fell into a hole"),
            "{text}"
        );
        assert!(text.contains("max next Q is 0"), "{text}");
        assert!(
            !text.contains("slipped"),
            "Down from 1 does lead to 5: {text}"
        );
        // Right from 1 (row 1, column 2) leads to 2; landing on 5 is a slip.
        let slip = describe_update(&QUpdate { action: 2, ..u }, &Map::four_by_four());
        assert!(
            slip.contains(
                "landed on row 2, column 2. The ice slipped: Right would have led to row 1, column 3. It fell"
            ),
            "{slip}"
        );
    }
}
