//! What the planning lesson plans on and how, as the URL names them: `method=value|policy`
//! and `problem=lake|mdp`.

/// Which planner the planning lesson steps.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PlanMethod {
    /// Value iteration: every sweep backs each state up with its best action.
    #[default]
    Value,
    /// Policy iteration: evaluate one policy sweep by sweep, then make it greedy.
    Policy,
}

impl PlanMethod {
    /// Both, in the order the lesson offers them.
    pub const ALL: [PlanMethod; 2] = [PlanMethod::Value, PlanMethod::Policy];

    /// The value of `method=` in the URL.
    pub fn id(self) -> &'static str {
        match self {
            PlanMethod::Value => "value",
            PlanMethod::Policy => "policy",
        }
    }

    /// The method's name in the page.
    pub fn title(self) -> &'static str {
        match self {
            PlanMethod::Value => "Value iteration",
            PlanMethod::Policy => "Policy iteration",
        }
    }

    /// The method named by `id`, if any.
    pub fn from_id(id: &str) -> Option<PlanMethod> {
        PlanMethod::ALL.into_iter().find(|m| m.id() == id)
    }
}

/// Which model the planning lesson plans on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PlanProblem {
    /// The FrozenLake map and slipperiness of the settings.
    #[default]
    Lake,
    /// The first lesson's three-state MDP.
    Mdp,
}

impl PlanProblem {
    /// Both, in the order the lesson offers them.
    pub const ALL: [PlanProblem; 2] = [PlanProblem::Lake, PlanProblem::Mdp];

    /// The value of `problem=` in the URL.
    pub fn id(self) -> &'static str {
        match self {
            PlanProblem::Lake => "lake",
            PlanProblem::Mdp => "mdp",
        }
    }

    /// The problem's name in the page.
    pub fn title(self) -> &'static str {
        match self {
            PlanProblem::Lake => "FrozenLake (the map below)",
            PlanProblem::Mdp => "The three-state MDP",
        }
    }

    /// The problem named by `id`, if any.
    pub fn from_id(id: &str) -> Option<PlanProblem> {
        PlanProblem::ALL.into_iter().find(|p| p.id() == id)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_read_back_and_unknown_ones_do_not() {
        for m in PlanMethod::ALL {
            assert_eq!(PlanMethod::from_id(m.id()), Some(m));
        }
        for p in PlanProblem::ALL {
            assert_eq!(PlanProblem::from_id(p.id()), Some(p));
        }
        assert_eq!(PlanMethod::from_id("Value"), None);
        assert_eq!(PlanProblem::from_id(""), None);
    }
}
