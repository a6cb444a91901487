//! The Q-learning run as the agent holds it: no lake, only a table of numbers with one row per
//! observation (the state number) and one column per action number, the row it is in, and
//! the reward its last step paid. Watching this table while the lake trains shows the lesson's
//! point: the agent never learns a map, only which action numbers paid off from which state
//! numbers.

use super::view::QLearningView;

/// One row of the agent's table.
#[derive(Debug, Clone, PartialEq)]
pub struct AgentRow {
    /// The observation (state number).
    pub state: usize,
    /// Q(state, a) for the action numbers 0 to 3, as shown (three decimals).
    pub values: Vec<String>,
    /// Whether the agent is in this state now.
    pub current: bool,
    /// The action number whose value the last update changed, in this row.
    pub updated: Option<usize>,
}

/// The agent's table and what its last step told it.
#[derive(Debug, Clone, PartialEq)]
pub struct AgentTable {
    /// One row per observation, in order.
    pub rows: Vec<AgentRow>,
    /// What the agent was told last, in words with numbers only.
    pub readout: String,
}

/// The table of `view`, whose lake has `states` states and 4 actions.
pub fn agent_table(view: &QLearningView, states: usize) -> AgentTable {
    const ACTIONS: usize = 4;
    let q = view.picture.q.as_deref().unwrap_or(&[]);
    let rows = (0..states)
        .map(|state| AgentRow {
            state,
            values: (0..ACTIONS)
                .map(|a| format!("{:.3}", q.get(state * ACTIONS + a).copied().unwrap_or(0.0)))
                .collect(),
            current: view.picture.agent == Some(state),
            updated: view
                .picture
                .updated
                .filter(|&(s, _)| s == state)
                .map(|(_, a)| a),
        })
        .collect();
    let readout = match view.update {
        Some(u) => format!(
            "Episode {}, step {}: in observation {} the agent took action {}, was paid {} and \
             now observes {}.",
            u.episode + 1,
            u.t + 1,
            u.state,
            u.action,
            u.reward,
            u.next_state
        ),
        None => "No step yet: press Step or Train.".to_string(),
    };
    AgentTable { rows, readout }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::q_learning::lab::Lab;
    use crate::settings::Settings;
    use icepole::env::frozen_lake::Map;

    #[test]
    fn the_table_is_the_views_q_values_by_state_number() {
        let settings = Settings {
            slippery: false,
            seed: 3,
            ..Settings::default()
        };
        let map = Map::four_by_four();
        let mut lab = Lab::new(map.clone(), &settings, None);
        let before = agent_table(&QLearningView::of(&lab, &map, 2000), 16);
        assert_eq!(before.rows.len(), 16);
        assert!(before.rows.iter().all(|r| r.values == ["0.000"; 4]));
        assert!(before.readout.starts_with("No step yet"));
        // Train until the first reward reaches the table.
        let mut steps = 0;
        while lab
            .table()
            .is_some_and(|q| q.values().iter().all(|&v| v == 0.0))
        {
            lab.step();
            steps += 1;
            assert!(steps < 200_000, "no goal in 200000 steps");
        }
        let view = QLearningView::of(&lab, &map, 2000);
        let table = agent_table(&view, 16);
        let q = view.picture.q.clone().unwrap();
        for row in &table.rows {
            for a in 0..4 {
                assert_eq!(row.values[a], format!("{:.3}", q[row.state * 4 + a]));
            }
        }
        let u = view.update.unwrap();
        // The update that paid: from the state beside the goal, into the goal (15).
        assert_eq!((u.next_state, u.reward), (15, 1.0));
        assert_eq!(table.rows[u.state].updated, Some(u.action));
        assert_eq!(table.rows.iter().filter(|r| r.updated.is_some()).count(), 1);
        assert!(table.readout.contains(&format!(
            "in observation {} the agent took action {}, was paid 1 and now observes 15.",
            u.state, u.action
        )));
        // Nothing in it names a tile or a direction.
        for word in ["hole", "goal", "left", "right", "up", "down"] {
            assert!(!table.readout.to_lowercase().contains(word), "{word}");
        }
    }
}
