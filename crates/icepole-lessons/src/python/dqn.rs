//! The DQN lesson's recipe in PyTorch. A DQN run cannot be replayed bit for bit in PyTorch
//! (float32 against icepole's f64, and PyTorch's own initialisation and sampling), so this
//! script is the same recipe in law, not in bits; it says so. Every setting is written out from
//! the recipe's [`DqnConfig`], so the script cannot drift from the page.

use icepole::agents::dqn::{
    DqnConfig, EpsilonSchedule, LossKind, LossScope, Sampling, TargetNetwork, TrainSchedule,
};

use super::script::{Tag, float, python_bool};
use crate::dqn::mirror::DqnMirror;
use crate::stats::trailing_mean;

/// The recipe's settings: one constant per choice it makes, a line each.
fn constants(c: &DqnConfig) -> String {
    let hidden: Vec<String> = c.hidden.iter().map(ToString::to_string).collect();
    let (every, learning_starts) = match c.train {
        TrainSchedule::AfterEachEpisode => (0, 0),
        TrainSchedule::EverySteps {
            every,
            learning_starts,
        } => (every, learning_starts),
    };
    let epsilon = match c.epsilon {
        EpsilonSchedule::LessonLogDecay { min, decay } => format!(
            "EPSILON = \"lesson\"  # max(MIN, min(eps, 1 - log10((e + 1) * DECAY))) per episode e\nEPSILON_MIN = {}\nEPSILON_DECAY = {}",
            float(min),
            float(decay)
        ),
        EpsilonSchedule::LinearPerStep { start, end, steps } => format!(
            "EPSILON = \"linear\"  # from START to END over STEPS environment steps\nEPSILON_START = {}\nEPSILON_END = {}\nEPSILON_STEPS = {steps}",
            float(start),
            float(end)
        ),
    };
    let (target, tau, copy_every) = match c.target_network {
        TargetNetwork::None => ("None", 0.0, 0),
        TargetNetwork::Hard { every } => ("\"hard\"", 1.0, every),
        TargetNetwork::Soft { tau } => ("\"soft\"", tau, 0),
    };
    let (loss, delta) = match c.loss {
        LossKind::Mse => ("\"mse\"", 1.0),
        LossKind::Huber { delta } => ("\"huber\"", delta),
    };
    format!(
        "HIDDEN = [{hidden}]
EPISODES = {episodes}
MAX_EPISODE_STEPS = {max_steps}  # CartPole-v0
GAMMA = {gamma}
LEARNING_RATE = {lr}
BATCH_SIZE = {batch}
REPLAY_CAPACITY = {capacity}
SAMPLE_WITH_REPLACEMENT = {with_replacement}
TRAIN_EVERY = {every}  # 0: one update after each episode, as the lesson's code
LEARNING_STARTS = {learning_starts}
{epsilon}
LOSS = {loss}
HUBER_DELTA = {delta}
LOSS_ON_TAKEN_ACTION_ONLY = {taken}
TARGET_NETWORK = {target}  # None: targets from the network being trained
TAU = {tau}
COPY_EVERY = {copy_every}
DOUBLE_DQN = {double}
BOOTSTRAP_ON_TRUNCATION = {bootstrap}
MAX_GRAD_NORM = {grad_norm}
SOLVE_MEAN = {solve_mean}
SOLVE_WINDOW = {solve_window}",
        hidden = hidden.join(", "),
        episodes = c.episodes,
        max_steps = c.max_episode_steps,
        gamma = float(c.gamma),
        lr = float(c.learning_rate),
        batch = c.batch_size,
        capacity = c.replay_capacity,
        with_replacement = python_bool(c.sampling == Sampling::WithReplacement),
        taken = python_bool(c.loss_scope == LossScope::TakenAction),
        tau = float(tau),
        double = python_bool(c.double_dqn),
        bootstrap = python_bool(c.bootstrap_on_truncation),
        grad_norm = c.max_grad_norm.map_or("None".to_string(), float),
        solve_mean = float(c.solve_mean),
        solve_window = c.solve_window,
        delta = float(delta),
    )
}

/// The values of the DQN template (`python/dqn.py`) for the recipe `config`, named `recipe`,
/// seeded with `seed`.
pub fn values(config: &DqnConfig, recipe: &str, seed: u64) -> Vec<(&'static str, String)> {
    vec![
        ("RECIPE", recipe.to_string()),
        ("SETTINGS", format!("SEED = {seed}\n{}", constants(config))),
    ]
}

/// The recipe's settings as the keyword arguments of `dict(...)`, indented for the seeds
/// script's table of recipes: `KEY = value  # why` becomes `KEY=value,  # why`.
pub fn keywords(config: &DqnConfig) -> String {
    let mut out = Vec::new();
    for line in constants(config).lines() {
        let (code, why) = line.split_once("  # ").unwrap_or((line, ""));
        let (key, value) = code.split_once(" = ").unwrap_or((code, ""));
        let why = if why.is_empty() {
            String::new()
        } else {
            format!("  # {why}")
        };
        out.push(format!("        {key}={value},{why}"));
    }
    out.join("\n")
}

/// The line the code panel lights for `run` and the values it touched, as the page last
/// heard from the trainer: while `training`, the update (or, before the first update, the
/// step) with the episode, epsilon, the memory's length and the latest loss; once the run is
/// over, the solved check with its trailing mean. No line before the first episode.
pub fn live(run: &DqnMirror, training: bool) -> (Option<Tag>, Vec<(String, String)>) {
    let lengths = run.lengths();
    let Some(episode) = lengths.len().checked_sub(1) else {
        return (None, Vec::new());
    };
    let at = |values: &[f64]| values.get(episode).copied().unwrap_or(f64::NAN);
    let mut values = vec![("episode".to_string(), episode.to_string())];
    if run.finished() {
        let mean = trailing_mean(lengths, run.solve_window())
            .last()
            .copied()
            .unwrap_or(f64::NAN);
        values.push(("mean".into(), format!("{mean:.2}")));
        return (Some(Tag::Summary), values);
    }
    if !training {
        return (None, Vec::new());
    }
    values.push((
        "epsilon(episode)".into(),
        format!("{:.3}", at(run.epsilons())),
    ));
    values.push(("len(memory)".into(), format!("{}", at(run.replay_fills()))));
    let loss = at(run.losses());
    if loss.is_nan() {
        return (Some(Tag::Step), values);
    }
    values.push(("loss".into(), format!("{loss:.4}")));
    (Some(Tag::Update), values)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::python::script::Script;
    use crate::python::templates::DQN;

    #[test]
    fn every_setting_is_written_from_the_config() {
        let fill = |c: &DqnConfig, seed| {
            Script::fill(&DQN.source(), &values(c, "test", seed))
                .unwrap()
                .text()
        };
        let improved = fill(&DqnConfig::improved(), 3);
        for line in [
            "SEED = 3",
            "HIDDEN = [24, 48]",
            "GAMMA = 0.99",
            "LEARNING_RATE = 0.001",
            "LEARNING_STARTS = 500",
            "EPSILON_STEPS = 5000",
            "TARGET_NETWORK = \"soft\"",
            "TAU = 0.01",
            "DOUBLE_DQN = True",
            "LOSS_ON_TAKEN_ACTION_ONLY = True",
        ] {
            assert!(improved.contains(line), "{line} missing");
        }
        let lesson = fill(&DqnConfig::lesson(), 0);
        assert!(lesson.contains("TRAIN_EVERY = 0"));
        assert!(lesson.contains("TARGET_NETWORK = None"));
        assert!(lesson.contains("BOOTSTRAP_ON_TRUNCATION = False"));
    }

    /// The panel follows the run: nothing lit before it trains, the step until the first
    /// update (the lesson's recipe trains after each episode), then the update with the
    /// numbers of the last finished episode, and the solved check once it is over.
    #[test]
    fn the_lit_line_follows_the_run() {
        use crate::dqn::lesson_job::DqnLessonJob;
        use crate::dqn::params::{DqnParam, Overrides, Recipe};

        // Forty episodes: past the 500 warm-up steps, and over before it could be solved.
        let mut short = Overrides::default();
        short.set(DqnParam::Episodes, 40.0);
        let mut mirror = DqnMirror::new(Recipe::Improved, &short, 5).unwrap();
        assert_eq!(live(&mirror, true), (None, Vec::new()));
        let mut job = DqnLessonJob::new(Recipe::Improved, &short, 5, 1).unwrap();
        let t = core::cell::Cell::new(0.0);
        let now = || {
            t.set(t.get() + 1.0);
            t.get()
        };
        let mut seen = Vec::new();
        while !mirror.finished() {
            mirror.apply(job.run_for(5.0, now)).unwrap();
            let (tag, values) = live(&mirror, true);
            if let Some(tag) = tag.filter(|t| seen.last() != Some(t)) {
                seen.push(tag);
            }
            if tag == Some(Tag::Update) {
                let last = mirror.episodes_done() - 1;
                assert_eq!(values[0], ("episode".into(), last.to_string()));
                let loss = format!("{:.4}", mirror.losses()[last]);
                assert_eq!(values[3], ("loss".into(), loss));
            }
        }
        // The improved recipe fills 500 warm-up steps before its first update.
        assert_eq!(seen, [Tag::Step, Tag::Update, Tag::Summary]);
        let (_, values) = live(&mirror, false);
        let lengths = mirror.lengths();
        assert_eq!(lengths.len(), 40);
        let mean = lengths.iter().map(|&l| f64::from(l)).sum::<f64>() / 40.0;
        assert_eq!(values[1], ("mean".into(), format!("{mean:.2}")));
    }
}
