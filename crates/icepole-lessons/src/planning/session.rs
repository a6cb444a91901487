//! The planning lesson's state machine: one planner (value or policy iteration) on one
//! problem, stepped a sweep at a time, with the history the page charts (each sweep's largest
//! change, each improvement of the policy) and how the planning ended.
//!
//! A step is one sweep of value iteration, or for policy iteration one evaluation sweep or one
//! improvement. With `gamma = 1` the core decides what happens and the session says so: it
//! converges (FrozenLake), runs out of its work budget with the estimate so far, or refuses
//! because rewards could be collected forever (the three-state MDP never ends).

use icepole::agents::planning::{
    CellBackup, PlanningError, PolicyIteration, PolicyStep, TOLERANCE, ValueIteration,
};

use super::problem::Problem;
use crate::settings::PlanMethod;

/// One sweep's largest change.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepPoint {
    /// Which sweep, from 1.
    pub sweep: usize,
    /// Its largest change of any value.
    pub delta: f64,
}

/// One improvement of policy iteration.
#[derive(Debug, Clone, PartialEq)]
pub struct ImprovementPoint {
    /// Which improvement, from 1.
    pub number: usize,
    /// The evaluation sweeps made before it.
    pub after_sweep: usize,
    /// The states whose action it changed (empty: the policy was stable).
    pub changed: Vec<usize>,
}

/// How the planning stands.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    /// Still sweeping.
    Running,
    /// Value iteration converged: no value moved by [`TOLERANCE`] or more.
    Converged,
    /// Policy iteration's last improvement changed nothing: the policy is optimal.
    Stable,
    /// The work budget is spent before convergence; the values are an estimate.
    OutOfBudget,
    /// With `gamma = 1` the core refused (at the start, or for the policy an improvement
    /// chose): the core's message.
    Refused(String),
}

enum Planner {
    Value(ValueIteration),
    Policy(PolicyIteration),
}

/// A planner on a problem, stepped by the learner.
pub struct Session {
    problem: Problem,
    method: PlanMethod,
    gamma: f64,
    planner: Option<Planner>,
    outcome: Outcome,
    deltas: Vec<SweepPoint>,
    improvements: Vec<ImprovementPoint>,
    /// Value iteration's greedy policy after the last sweep, and the sweep it last changed.
    greedy: Vec<usize>,
    greedy_changed_at: Option<usize>,
}

impl core::fmt::Debug for Session {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Session")
            .field("problem", &self.problem)
            .field("method", &self.method)
            .field("gamma", &self.gamma)
            .field("outcome", &self.outcome)
            .field("sweeps", &self.sweeps())
            .finish()
    }
}

impl Session {
    /// `method` on `problem` with discount `gamma`, before its first step. Policy iteration
    /// starts from action 0 everywhere.
    pub fn new(problem: Problem, method: PlanMethod, gamma: f64) -> Session {
        let mdp = problem.mdp();
        let planner: Result<Planner, PlanningError> = match method {
            PlanMethod::Value => ValueIteration::new(&mdp, gamma).map(Planner::Value),
            PlanMethod::Policy => {
                PolicyIteration::new(&mdp, gamma, problem.first_policy()).map(Planner::Policy)
            }
        };
        let (planner, outcome) = match planner {
            Ok(p) => (Some(p), Outcome::Running),
            Err(e) => (None, Outcome::Refused(e.to_string())),
        };
        Session {
            greedy: Vec::new(),
            problem,
            method,
            gamma,
            planner,
            outcome,
            deltas: Vec::new(),
            improvements: Vec::new(),
            greedy_changed_at: None,
        }
    }

    /// One step; false (and nothing changes) once the planning has ended.
    pub fn step(&mut self) -> bool {
        if self.outcome != Outcome::Running {
            return false;
        }
        match &mut self.planner {
            None => return false,
            Some(Planner::Value(vi)) => {
                let delta = vi.sweep();
                let sweep = vi.sweeps();
                self.deltas.push(SweepPoint { sweep, delta });
                let policy = vi.policy();
                if policy != self.greedy {
                    self.greedy_changed_at = Some(sweep);
                    self.greedy = policy;
                }
                if vi.is_converged() {
                    self.outcome = Outcome::Converged;
                } else if vi.is_out_of_budget() {
                    self.outcome = Outcome::OutOfBudget;
                }
            }
            Some(Planner::Policy(pi)) => match pi.step() {
                Some(PolicyStep::Evaluated { sweep, delta }) => {
                    self.deltas.push(SweepPoint { sweep, delta });
                }
                Some(PolicyStep::Improved { changed }) => {
                    self.improvements.push(ImprovementPoint {
                        number: self.improvements.len() + 1,
                        after_sweep: pi.sweeps(),
                        changed,
                    });
                }
                Some(PolicyStep::Stable) => {
                    self.improvements.push(ImprovementPoint {
                        number: self.improvements.len() + 1,
                        after_sweep: pi.sweeps(),
                        changed: Vec::new(),
                    });
                    self.outcome = Outcome::Stable;
                }
                Some(PolicyStep::Endless(found)) => {
                    self.outcome = Outcome::Refused(PlanningError::Endless(found).to_string());
                }
                None => self.outcome = Outcome::OutOfBudget,
            },
        }
        if self.outcome == Outcome::Running
            && let Some(Planner::Policy(pi)) = &self.planner
            && pi.is_out_of_budget()
        {
            self.outcome = Outcome::OutOfBudget;
        }
        true
    }

    /// Steps while `keep_going()` says so, until the planning ends; returns the steps made.
    pub fn run(&mut self, mut keep_going: impl FnMut() -> bool) -> usize {
        let mut steps = 0;
        while keep_going() && self.step() {
            steps += 1;
        }
        steps
    }

    /// `V(s)` now (all 0 before the first sweep, or when the core refused).
    pub fn values(&self) -> Vec<f64> {
        match &self.planner {
            Some(Planner::Value(vi)) => vi.values().to_vec(),
            Some(Planner::Policy(pi)) => pi.values().to_vec(),
            None => vec![0.0; self.problem.n_states()],
        }
    }

    /// The policy to draw: value iteration's greedy action of the last sweep (none before the
    /// first), policy iteration's current policy.
    pub fn policy(&self) -> Option<Vec<usize>> {
        match &self.planner {
            Some(Planner::Value(_)) if self.deltas.is_empty() => None,
            Some(Planner::Value(_)) => Some(self.greedy.clone()),
            Some(Planner::Policy(pi)) => Some(pi.policy().to_vec()),
            None => None,
        }
    }

    /// The backup of every action in `state` from the current values, term by term.
    pub fn explain(&self, state: usize) -> Option<CellBackup> {
        match &self.planner {
            Some(Planner::Value(vi)) => vi.explain(state),
            Some(Planner::Policy(pi)) => pi.explain(state),
            None => None,
        }
    }

    /// The `q(s, a)` of every action in `state` as the last value-iteration sweep computed
    /// them (the state's new value is the largest); `None` before the first sweep, for a state
    /// that does not exist, and for policy iteration.
    pub fn last_q(&self, state: usize) -> Option<Vec<f64>> {
        match &self.planner {
            Some(Planner::Value(vi)) if vi.sweeps() > 0 => {
                let n_actions = vi.q_values().len() / self.problem.n_states().max(1);
                let row = vi.q_values().chunks(n_actions.max(1)).nth(state)?;
                Some(row.to_vec())
            }
            _ => None,
        }
    }

    /// Whether the next policy-iteration step is an improvement (its evaluation converged).
    pub fn improves_next(&self) -> bool {
        matches!(&self.planner, Some(Planner::Policy(pi)) if pi.is_evaluated())
    }

    /// Sweeps made.
    pub fn sweeps(&self) -> usize {
        self.deltas.last().map_or(0, |p| p.sweep)
    }

    /// Every sweep's largest change.
    pub fn deltas(&self) -> &[SweepPoint] {
        &self.deltas
    }

    /// Policy iteration's improvements (the last one empty once stable).
    pub fn improvements(&self) -> &[ImprovementPoint] {
        &self.improvements
    }

    /// The last improvement that changed the policy: where it stopped changing, once stable.
    pub fn last_change(&self) -> Option<&ImprovementPoint> {
        self.improvements
            .iter()
            .rev()
            .find(|i| !i.changed.is_empty())
    }

    /// The sweep after which value iteration's greedy policy last changed.
    pub fn greedy_changed_at(&self) -> Option<usize> {
        self.greedy_changed_at
    }

    /// How the planning stands.
    pub fn outcome(&self) -> &Outcome {
        &self.outcome
    }

    /// The problem.
    pub fn problem(&self) -> &Problem {
        &self.problem
    }

    /// The method.
    pub fn method(&self) -> PlanMethod {
        self.method
    }

    /// The discount.
    pub fn gamma(&self) -> f64 {
        self.gamma
    }

    /// The convergence threshold, [`TOLERANCE`].
    pub fn tolerance(&self) -> f64 {
        TOLERANCE
    }
}

#[cfg(test)]
mod tests {
    use icepole::agents::discounted;
    use icepole::env::frozen_lake::Map;

    use super::*;

    #[test]
    fn value_iteration_steps_to_the_cores_solution() {
        let mut s = Session::new(Problem::four_by_four(true), PlanMethod::Value, 0.95);
        assert_eq!((s.sweeps(), s.policy()), (0, None));
        assert!(s.step());
        assert_eq!(s.deltas()[0].sweep, 1);
        s.run(|| true);
        assert_eq!(*s.outcome(), Outcome::Converged);
        assert!(!s.step(), "nothing after the end");
        let reference = discounted(&Problem::four_by_four(true).mdp(), 0.95).unwrap();
        assert_eq!(s.values(), reference.values);
        assert_eq!(s.sweeps(), reference.sweeps);
        // The greedy policy settles long before the values do.
        assert!(s.greedy_changed_at().unwrap() < s.sweeps() / 2);
    }

    #[test]
    fn policy_iteration_improves_until_stable_and_agrees_with_value_iteration() {
        let mut s = Session::new(Problem::four_by_four(false), PlanMethod::Policy, 0.9);
        assert_eq!(s.policy(), Some(vec![0; 16]), "always Left to begin with");
        s.run(|| true);
        assert_eq!(*s.outcome(), Outcome::Stable);
        let last = s.improvements().last().unwrap();
        assert!(last.changed.is_empty());
        let change = s.last_change().unwrap();
        assert!(change.number < last.number && change.after_sweep < last.after_sweep);
        let reference = discounted(&Problem::four_by_four(false).mdp(), 0.9).unwrap();
        for (v, r) in s.values().iter().zip(&reference.values) {
            assert!((v - r).abs() < 1e-9, "{v} vs {r}");
        }
    }

    #[test]
    fn gamma_one_says_what_the_core_says() {
        let s = Session::new(Problem::ThreeState, PlanMethod::Value, 1.0);
        let Outcome::Refused(why) = s.outcome() else {
            panic!("{:?}", s.outcome())
        };
        assert!(why.contains("gamma = 1"), "{why}");
        let mut s = Session::new(Problem::four_by_four(false), PlanMethod::Value, 1.0);
        s.run(|| true);
        assert_eq!(*s.outcome(), Outcome::Converged);
        assert_eq!(
            s.values()[0],
            1.0,
            "the firm lake's goal is reached for sure"
        );
        // "Always a0" pays nothing forever, a finite value; the first improvement sends s2 to
        // s1 and its +5 loop, whose sum has no end: policy iteration stops there.
        let mut s = Session::new(Problem::ThreeState, PlanMethod::Policy, 1.0);
        assert_eq!(*s.outcome(), Outcome::Running);
        s.run(|| true);
        assert!(
            matches!(s.outcome(), Outcome::Refused(_)),
            "{:?}",
            s.outcome()
        );
        assert!(s.sweeps() > 0 && s.improvements().is_empty());
    }

    #[test]
    fn the_budget_ends_a_slow_planning_with_its_estimate() {
        // A slippery corridor as long as a map may be, above a row of holes, with gamma = 1:
        // the safe move is a random walk along it, some hundred thousand sweeps.
        let map: Map = format!("S{}G,{}", "F".repeat(62), "H".repeat(64))
            .parse()
            .unwrap();
        let mut s = Session::new(
            Problem::Lake {
                map,
                slippery: true,
            },
            PlanMethod::Value,
            1.0,
        );
        s.run(|| true);
        assert_eq!(*s.outcome(), Outcome::OutOfBudget);
        assert!(s.deltas().last().unwrap().delta > TOLERANCE);
    }
}
