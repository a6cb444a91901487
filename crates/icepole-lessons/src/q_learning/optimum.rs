//! The yardstick the Q-learning lesson draws: value iteration's optimal expected discounted
//! return from the start, for the lake and discount on screen. It is computed once per
//! setting and remembered, never per render; and on a large lake it is computed a few sweeps
//! at a time (the page gives it a slice of each frame), so no frame waits on it. When the
//! core's work budget runs out first, the page says so and draws the estimate so far.

use std::cell::RefCell;

use icepole::agents::planning::{PlanningError, ValueIteration};
use icepole::env::frozen_lake::FrozenLake;

/// Sweeps taken between two looks at the clock.
const SWEEPS_PER_CHECK: usize = 4;

/// What value iteration said about a setting.
#[derive(Debug, Clone, PartialEq)]
pub enum Optimum {
    /// Converged: the optimal expected discounted return from the start.
    Converged(f64),
    /// The work budget ran out after `sweeps` sweeps; `value` is the estimate so far.
    Estimate {
        /// The estimate of the start's value.
        value: f64,
        /// The sweeps made.
        sweeps: usize,
    },
    /// There is no optimum to draw (gamma 0, or rewards that never end), and why.
    Unavailable(String),
}

impl Optimum {
    /// The value to draw as the reference line, if any.
    pub fn value(&self) -> Option<f64> {
        match self {
            Optimum::Converged(v) | Optimum::Estimate { value: v, .. } => Some(*v),
            Optimum::Unavailable(_) => None,
        }
    }

    /// The reference line's legend.
    pub fn legend(&self) -> Option<String> {
        match self {
            Optimum::Converged(v) => Some(format!("optimum, expected discounted return {v:.3}")),
            Optimum::Estimate { value, sweeps } => Some(format!(
                "optimum not converged after {sweeps} sweeps: estimate {value:.3}"
            )),
            Optimum::Unavailable(_) => None,
        }
    }
}

type Key = (String, bool, u64);

thread_local! {
    // The settings a page visits: a handful. A list is smaller code than a map.
    static KNOWN: RefCell<Vec<(Key, Optimum)>> = const { RefCell::new(Vec::new()) };
}

fn key(env: &FrozenLake, gamma: f64) -> Key {
    (env.map().to_string(), env.is_slippery(), gamma.to_bits())
}

/// The optimum of `env` with `gamma`, if it has been computed already.
pub fn known(env: &FrozenLake, gamma: f64) -> Option<Optimum> {
    let key = key(env, gamma);
    KNOWN.with(|k| {
        k.borrow()
            .iter()
            .find(|(known, _)| *known == key)
            .map(|(_, optimum)| optimum.clone())
    })
}

/// The share of the core's work budget a setting may take at once, on the spot: enough for
/// the 4 x 4 and 8 x 8 lakes at the lesson's discount (a few hundred thousand backups, a few
/// milliseconds); larger problems are left to an [`OptimumSearch`] in slices.
const AT_ONCE: usize = 50;

/// The optimum of `env` with `gamma` if it is known or quick to find, else `None`.
pub fn at_once(env: &FrozenLake, gamma: f64) -> Option<Optimum> {
    let mut search = OptimumSearch::new(env, gamma);
    let checks = search
        .planner
        .as_ref()
        .map_or(1, |p| p.max_sweeps() / AT_ONCE / SWEEPS_PER_CHECK);
    let mut left = checks;
    search
        .work(|| {
            left = left.saturating_sub(1);
            left > 0
        })
        .cloned()
}

/// Value iteration under way for one setting.
#[derive(Debug, Clone)]
pub struct OptimumSearch {
    key: Key,
    planner: Result<ValueIteration, String>,
    found: Option<Optimum>,
}

impl OptimumSearch {
    /// Starts (or, when it is known, recalls) the optimum of `env` with `gamma`.
    pub fn new(env: &FrozenLake, gamma: f64) -> OptimumSearch {
        let key = key(env, gamma);
        let found = known(env, gamma);
        let planner = if gamma == 0.0 {
            Err("with gamma 0 only the next reward counts".to_string())
        } else {
            ValueIteration::new(env.mdp(), gamma).map_err(|e| match e {
                PlanningError::Endless(_) => {
                    "with gamma 1 some rewards never end, so there is no finite optimum".into()
                }
                other => other.to_string(),
            })
        };
        OptimumSearch {
            key,
            planner,
            found,
        }
    }

    /// Sweeps while `keep_going()` says so (the caller checks its clock); returns the answer
    /// once there is one.
    pub fn work(&mut self, mut keep_going: impl FnMut() -> bool) -> Option<&Optimum> {
        if self.found.is_none() {
            let found = match &mut self.planner {
                Err(why) => Some(Optimum::Unavailable(why.clone())),
                Ok(planner) => loop {
                    if planner.is_converged() {
                        break Some(Optimum::Converged(planner.start_value()));
                    }
                    if planner.is_out_of_budget() {
                        break Some(Optimum::Estimate {
                            value: planner.start_value(),
                            sweeps: planner.sweeps(),
                        });
                    }
                    if !keep_going() {
                        break None;
                    }
                    for _ in 0..SWEEPS_PER_CHECK {
                        planner.sweep();
                    }
                },
            };
            if let Some(found) = &found {
                KNOWN.with(|k| k.borrow_mut().push((self.key.clone(), found.clone())));
            }
            self.found = found;
        }
        self.found.as_ref()
    }

    /// The answer, once there is one.
    pub fn found(&self) -> Option<&Optimum> {
        self.found.as_ref()
    }
}

#[cfg(test)]
mod tests {
    use icepole::agents::discounted;
    use icepole::env::frozen_lake::Map;

    use super::*;

    #[test]
    fn the_search_in_slices_gives_the_cores_optimum_and_is_remembered() {
        let env = FrozenLake::new(Map::four_by_four(), true);
        let expected = discounted(env.mdp(), 0.99).unwrap().start_value(env.mdp());
        let mut search = OptimumSearch::new(&env, 0.99);
        let mut slices = 0;
        while search
            .work(|| {
                slices += 1;
                slices % 3 != 0
            })
            .is_none()
        {}
        assert!(slices > 3, "the search took several slices");
        // The same sweeps as the core's solver, but it stops one sweep later than the
        // solver's check of the values, so compare to the tolerance.
        let value = search.found().unwrap().value().unwrap();
        assert!(
            (value - expected).abs() < 1e-9,
            "{value} against {expected}"
        );
        assert_eq!(known(&env, 0.99), search.found().cloned());
        assert!(OptimumSearch::new(&env, 0.99).found().is_some());
    }

    #[test]
    fn gamma_zero_and_endless_rewards_have_no_line_and_say_why() {
        let env = FrozenLake::new(Map::four_by_four(), false);
        let mut zero = OptimumSearch::new(&env, 0.0);
        assert!(matches!(zero.work(|| true), Some(Optimum::Unavailable(_))));
        // FrozenLake's episodes end, so gamma 1 converges.
        let mut one = OptimumSearch::new(&env, 1.0);
        assert_eq!(one.work(|| true), Some(&Optimum::Converged(1.0)));
    }

    #[test]
    fn a_slow_lake_runs_out_of_budget_and_gives_its_estimate() {
        let map: Map = format!("S{}G,{}", "F".repeat(62), "H".repeat(64))
            .parse()
            .unwrap();
        let env = FrozenLake::new(map, true);
        let mut search = OptimumSearch::new(&env, 1.0);
        let found = search.work(|| true).cloned().unwrap();
        let Optimum::Estimate { value, sweeps } = found else {
            panic!("{found:?}");
        };
        assert!(value > 0.0 && value < 1.0 && sweeps > 1000);
        assert!(found.legend().unwrap().contains("not converged after"));
    }
}
