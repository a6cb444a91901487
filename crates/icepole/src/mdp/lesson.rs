//! The lesson's three-state MDP.

use alloc::vec;

use super::table::{Mdp, Transition};

/// An outcome that does not end the episode.
const fn to(probability: f64, next_state: usize, reward: f64) -> Transition {
    Transition {
        probability,
        next_state,
        reward,
        terminated: false,
    }
}

impl Mdp {
    /// The lesson's three-state MDP: states s0, s1, s2; actions a0, a1; start in s0; no
    /// terminal states.
    ///
    /// | state | action | outcomes (probability -> next state, reward) |
    /// |---|---|---|
    /// | s0 | a0 | 0.5 -> s0; 0.5 -> s2 |
    /// | s0 | a1 | 1.0 -> s2 |
    /// | s1 | a0 | 0.7 -> s0 (+5); 0.1 -> s1; 0.2 -> s2 |
    /// | s1 | a1 | 0.95 -> s1; 0.05 -> s2 |
    /// | s2 | a0 | 0.4 -> s0; 0.6 -> s2 |
    /// | s2 | a1 | 0.3 -> s0 (-1); 0.3 -> s1; 0.4 -> s2 |
    pub fn lesson() -> Self {
        let outcomes = vec![
            vec![to(0.5, 0, 0.0), to(0.5, 2, 0.0)],
            vec![to(1.0, 2, 0.0)],
            vec![to(0.7, 0, 5.0), to(0.1, 1, 0.0), to(0.2, 2, 0.0)],
            vec![to(0.95, 1, 0.0), to(0.05, 2, 0.0)],
            vec![to(0.4, 0, 0.0), to(0.6, 2, 0.0)],
            vec![to(0.3, 0, -1.0), to(0.3, 1, 0.0), to(0.4, 2, 0.0)],
        ];
        // Built directly: the table is valid, which `lesson_mdp_is_valid` checks through `new`.
        Self::from_parts(3, 2, vec![1.0, 0.0, 0.0], outcomes)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lesson_mdp_is_valid() {
        let mdp = Mdp::lesson();
        let rebuilt = Mdp::new(3, 2, mdp.initial().to_vec(), mdp.all_outcomes().to_vec());
        assert_eq!(rebuilt.as_ref(), Ok(&mdp));
        assert_eq!(mdp.outcomes(2, 1).len(), 3);
        assert_eq!(mdp.outcomes(2, 1)[0].reward, -1.0);
        assert_eq!(mdp.outcomes(1, 1)[0].probability, 0.95);
        assert_eq!(mdp.initial(), &[1.0, 0.0, 0.0]);
    }
}
