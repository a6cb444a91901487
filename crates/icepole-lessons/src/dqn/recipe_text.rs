//! The recipes described in words, built from their [`DqnConfig`]s: the page's text cannot
//! drift from the code it describes, because it is made from it.

use icepole::agents::dqn::{
    DqnConfig, EpsilonSchedule, LossKind, LossScope, Sampling, TargetNetwork, TrainSchedule,
};

/// A whole number with thousands separators, as the page writes counts ("10,000").
pub fn grouped(n: usize) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(c);
    }
    out
}

/// One short phrase per choice the recipe makes, in a fixed order: network, updates, replay
/// sampling, loss, targets, discount, time limit, exploration, optimiser.
pub fn describe(c: &DqnConfig) -> Vec<String> {
    let sizes: Vec<String> = c.layer_sizes().iter().map(ToString::to_string).collect();
    let mut out = vec![format!(
        "a {} network with ReLU hidden layers",
        sizes.join("-")
    )];
    out.push(match c.train {
        TrainSchedule::AfterEachEpisode => format!(
            "one update after each episode, on a batch of up to {} transitions",
            c.batch_size
        ),
        TrainSchedule::EverySteps {
            every,
            learning_starts,
        } => format!(
            "an update of {} transitions every {} once the replay memory holds {} \
             (the warm-up)",
            c.batch_size,
            if every == 1 {
                "step".to_string()
            } else {
                format!("{every} steps")
            },
            grouped(learning_starts)
        ),
    });
    out.push(format!(
        "a replay memory of {} transitions, batches drawn {}",
        grouped(c.replay_capacity),
        match c.sampling {
            Sampling::WithoutReplacement => "without replacement",
            Sampling::WithReplacement => "with replacement",
        }
    ));
    let loss = match c.loss {
        LossKind::Mse => "the mean squared error".to_string(),
        LossKind::Huber { delta } => format!("the Huber loss (threshold {delta})"),
    };
    out.push(match c.loss_scope {
        LossScope::AllActions => {
            format!("{loss} over both outputs, the untaken action's target being its own value")
        }
        LossScope::TakenAction => format!("{loss} on the taken action's Q-value only"),
    });
    out.push(match c.target_network {
        TargetNetwork::None => "targets from the very network being trained".to_string(),
        TargetNetwork::Hard { every } => format!(
            "targets from a copy of the network refreshed every {} steps",
            grouped(every)
        ),
        TargetNetwork::Soft { tau } => format!(
            "targets from a target network that follows the trained one slowly \
             (tau = {tau} per update)"
        ),
    });
    if c.double_dqn {
        out.push(
            "double DQN: the trained network picks the next action, the target network \
             values it"
                .to_string(),
        );
    }
    out.push(format!("γ = {}", c.gamma));
    out.push(if c.bootstrap_on_truncation {
        format!(
            "the {}-step time limit not treated as a fall (only a real fall stops the \
             bootstrap)",
            c.max_episode_steps
        )
    } else {
        format!(
            "the {}-step time limit treated like a fall",
            c.max_episode_steps
        )
    });
    out.push(match c.epsilon {
        EpsilonSchedule::LessonLogDecay { min, decay } => {
            // The lesson's log term, 1 - log10((e + 1) decay), reaches the floor first.
            let floor_from = (0..c.episodes)
                .find(|&e| 1.0 - libm::log10((e as f64 + 1.0) * decay) <= min)
                .unwrap_or(c.episodes);
            format!("an epsilon that falls per episode to {min} by episode {floor_from}")
        }
        EpsilonSchedule::LinearPerStep { start, end, steps } => format!(
            "epsilon falling from {start} to {end} over {} steps",
            grouped(steps)
        ),
    });
    out.push(format!("Adam with learning rate {}", c.learning_rate));
    out
}

/// The phrases as one sentence: "a, b, ... and z".
pub fn sentence(parts: &[String]) -> String {
    match parts {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} and {last}", init.join(", ")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_improved_recipe_is_described_as_it_is_configured() {
        let text = sentence(&describe(&DqnConfig::improved()));
        for part in [
            "once the replay memory holds 500",
            "over 5,000 steps",
            "the mean squared error on the taken action",
            "double DQN",
            "tau = 0.01",
            "γ = 0.99",
            "learning rate 0.001",
        ] {
            assert!(text.contains(part), "{part:?} missing from {text}");
        }
        assert!(!text.contains("Huber"));
    }

    #[test]
    fn the_lessons_recipe_is_described_with_its_flaws() {
        let text = sentence(&describe(&DqnConfig::lesson()));
        for part in [
            "a 4-24-48-2 network",
            "one update after each episode",
            "without replacement",
            "very network being trained",
            "γ = 1",
            "time limit treated like a fall",
            "to 0.01 by episode 9",
            "learning rate 0.01",
        ] {
            assert!(text.contains(part), "{part:?} missing from {text}");
        }
    }

    #[test]
    fn counts_get_thousands_separators() {
        assert_eq!(grouped(5), "5");
        assert_eq!(grouped(5000), "5,000");
        assert_eq!(grouped(100_000), "100,000");
        assert_eq!(grouped(1_000_000), "1,000,000");
    }
}
