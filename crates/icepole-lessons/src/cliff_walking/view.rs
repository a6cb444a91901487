//! What the CliffWalking lesson shows: the status line, the three mean curves of the chart,
//! each agent's grid and a sentence on its paths, and the answers to the learner's guesses.

use icepole::agents::TdAlgorithm;

use super::lab::CliffLab;
use super::path_kind::PathKind;
use super::picture::CliffPicture;
use super::tally::Tally;
use crate::counted::counted;
use crate::stats::moving_average;

/// Episodes each point of the chart averages over (after the mean over seeds).
pub const SMOOTHING: usize = 10;
/// The last episodes whose mean the status line reports (the book's settled phase).
pub const SETTLED: usize = 100;

/// One agent's part of the page.
#[derive(Debug, Clone, PartialEq)]
pub struct AgentView {
    /// The agent's name.
    pub name: &'static str,
    /// What its grid shows.
    pub picture: CliffPicture,
    /// Where its greedy paths go, in words that follow its name.
    pub summary: String,
    /// The grid's accessible name.
    pub label: String,
}

/// Everything the lesson shows.
#[derive(Debug, Clone, PartialEq)]
pub struct CliffView {
    /// Finished episodes over all, in `[0, 1]`.
    pub progress: f64,
    /// Episodes every run has finished.
    pub episodes_done: usize,
    /// The status line.
    pub status: String,
    /// Each agent's name and its smoothed mean sum of rewards per episode (point `i` is the
    /// mean of episodes `i .. i + SMOOTHING`).
    pub curves: Vec<(&'static str, Vec<f64>)>,
    /// The chart's accessible name.
    pub chart_label: String,
    /// The three agents, in [`TdAlgorithm::ALL`]'s order.
    pub agents: Vec<AgentView>,
    /// The answers to the guesses, once every run is over.
    pub answers: Option<Vec<String>>,
    /// Why the race cannot run, or what it had to cut.
    pub notes: Vec<String>,
}

/// `19 by the top row, 1 never reaching the goal` (the kinds that occur, most first).
fn kinds_sentence(mut counts: [usize; 4]) -> String {
    let mut words = Vec::new();
    // The largest count left each time (the first kind on ties), until none is left.
    while let Some((i, &c)) = counts.iter().enumerate().rev().max_by_key(|(_, c)| **c) {
        if c == 0 {
            break;
        }
        words.push(format!("{c} {}", PathKind::ALL[i].short()));
        counts[i] = 0;
    }
    words.join(", ")
}

/// Each agent's mean sum of rewards over the last [`SETTLED`] episodes (fewer if fewer have
/// run), averaged over its seeds, to one decimal: `("Q-learning", "-50.3")`, in
/// [`TdAlgorithm::ALL`]'s order; `None` before any episode.
pub fn recent_means(t: &Tally) -> Option<Vec<(&'static str, String)>> {
    TdAlgorithm::ALL
        .into_iter()
        .map(|a| Some((a.name(), format!("{:.1}", t.recent_mean(a, SETTLED)?))))
        .collect()
}

/// `Q-learning -50.3, SARSA -26.6, Expected SARSA -20.9`, or `None` before any episode.
fn recent_means_sentence(t: &Tally) -> Option<String> {
    let parts: Vec<String> = recent_means(t)?
        .into_iter()
        .map(|(name, mean)| format!("{name} {mean}"))
        .collect();
    Some(parts.join(", "))
}

impl CliffView {
    /// The view of `lab`; `clamped` when the settings asked for more episodes than it runs.
    pub fn of(lab: &CliffLab, clamped: bool) -> CliffView {
        let race = lab.race();
        let t = race.tally();
        let c = race.config();
        let done = t.episodes_done();
        let seeds = t.seeds();
        let of_seeds = counted(seeds as u64, "seed");
        let ground = if c.slippery { "slippery" } else { "firm" };
        let settings = format!(
            "3 agents x {}, {} episodes each, epsilon {}, alpha {}, gamma {}, {ground} ground",
            of_seeds, c.episodes, c.epsilon, c.alpha, c.gamma
        );
        let recent = recent_means_sentence(t);
        let window = SETTLED.min(done);
        let status = match (race.is_started(), &recent) {
            (false, _) => {
                format!("Ready: {settings}. Guess each agent's path below, then press Train.")
            }
            (true, None) => match t.runs_over() {
                0 => format!("Training: {settings}."),
                over => format!(
                    "Training: {settings}. {over} of {} runs are over; until all are, each curve is the mean of its agent's runs that are.",
                    3 * seeds
                ),
            },
            (true, Some(means)) => format!(
                "Episode {done} of {} for every run. Mean sum of rewards over the last {window} episodes: {means}.",
                c.episodes
            ),
        };
        let curves = TdAlgorithm::ALL
            .into_iter()
            .map(|a| (a.name(), moving_average(&t.curve(a), SMOOTHING)))
            .collect();
        let chart_label = format!(
            "Chart of the sum of rewards per episode, averaged over {} and smoothed over {SMOOTHING} episodes, for Q-learning, SARSA and Expected SARSA. {}",
            of_seeds,
            match (&recent, t.runs_over()) {
                (Some(m), _) => format!("Over the last {window} episodes: {m}."),
                (None, 0) => "No episode has finished yet.".to_string(),
                (None, over) => format!(
                    "{over} of {} runs are over so far, and each curve averages its agent's.",
                    3 * seeds
                ),
            }
        );
        let agents = TdAlgorithm::ALL
            .into_iter()
            .map(|a| {
                let counts = t.kind_counts(a);
                let summary = if counts.iter().sum::<usize>() == 0 {
                    "no greedy path yet.".to_string()
                } else {
                    format!("greedy paths of {of_seeds}: {}.", kinds_sentence(counts))
                };
                let label = format!(
                    "{}'s greedy paths on the 4 by 12 grid after {done} episodes. The cliff fills the bottom row between the start, bottom left, and the goal, bottom right. {} {summary}",
                    a.name(),
                    a.name()
                );
                AgentView {
                    name: a.name(),
                    picture: CliffPicture::of(&t.paths(a), seeds),
                    summary,
                    label,
                }
            })
            .collect();
        let answers = lab
            .prompt()
            .answers(t)
            .map(|list| list.iter().map(|a| a.sentence()).collect());
        let mut notes = Vec::new();
        if let Some(e) = race.error() {
            notes.push(format!("These settings cannot be trained: {e}."));
        }
        for (spec, why) in race.failures() {
            let name = spec.algorithm.name();
            notes.push(format!(
                "{name} on seed {} could not finish: {why} {name}'s mean leaves that seed out; the other runs go on.",
                spec.seed
            ));
        }
        if clamped {
            notes.push(format!(
                "This page runs at most {} episodes per run (it keeps all {} runs in memory); using {}.",
                super::race_config::MAX_RACE_EPISODES,
                3 * seeds,
                c.episodes
            ));
        }
        if race.stopped_runs() > 0 {
            notes.push(format!(
                "{} runs stopped after {} steps without finishing their episodes; their curves end there.",
                race.stopped_runs(),
                super::run::MAX_STEPS_PER_RUN
            ));
        }
        if c.slippery {
            notes.push(format!("On slippery ground every episode is far longer, so the race takes several seconds; each grid draws one episode of each greedy policy, sampled with its run's seed (at most {} moves).", super::tally::GREEDY_EPISODE_CAP));
        }
        CliffView {
            progress: race.progress(),
            episodes_done: done,
            status,
            curves,
            chart_label,
            agents,
            answers,
            notes,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cliff_walking::race_config::RaceConfig;
    use crate::settings::{Lesson, Settings};

    #[test]
    fn the_view_follows_the_race_from_ready_to_answers() {
        let s = Settings::default().switched_to(Lesson::CliffWalking);
        let config = RaceConfig::from_settings(&Settings {
            seeds: 3,
            episodes: 60,
            seed: 1,
            ..s
        });
        let mut lab = CliffLab::new(config);
        let v = CliffView::of(&lab, false);
        assert!(v.status.starts_with("Ready: 3 agents x 3 seeds, 60 episodes each, epsilon 0.1, alpha 0.5, gamma 1, firm ground."), "{}", v.status);
        assert!(v.curves.iter().all(|(_, c)| c.is_empty()));
        assert_eq!(v.agents[1].summary, "no greedy path yet.");
        lab.play();
        while lab.frame(|| 0.0) {}
        let v = CliffView::of(&lab, true);
        assert!(v.status.starts_with("Episode 60 of 60 for every run. Mean sum of rewards over the last 60 episodes: Q-learning -"), "{}", v.status);
        assert_eq!(v.curves[0].1.len(), 60 - SMOOTHING + 1);
        assert_eq!(
            v.agents[0].summary,
            "greedy paths of 3 seeds: 3 along the edge."
        );
        assert!(
            v.agents[0]
                .label
                .ends_with("Q-learning greedy paths of 3 seeds: 3 along the edge.")
        );
        assert_eq!(v.agents[0].picture.strokes.len(), 1);
        assert_eq!(v.agents[0].picture.strokes[0].share, 1.0);
        let answers = v.answers.unwrap();
        assert!(
            answers[0].starts_with(
                "Q-learning: the greedy path goes along the cliff's edge in 3 of 3 runs."
            ),
            "{}",
            answers[0]
        );
        assert!(v.notes[0].starts_with("This page runs at most 2000 episodes per run"));
        assert_eq!(
            kinds_sentence([0, 1, 19, 0]),
            "19 by the top row, 1 by the middle row"
        );
    }
}
