//! The MDP lesson's random walk in Python. The lesson's three-state MDP is not a Gymnasium
//! environment, so the script writes its table out (made from the core's own [`Mdp`]) and
//! samples it as Gymnasium's toy-text environments do: one uniform draw per outcome, the first
//! outcome whose running sum of probabilities exceeds it.

use icepole::agents::dqn::PythonFloat;
use icepole::mdp::Mdp;

use super::script::{float, python_bool};
use crate::mdp::walk::{MdpWalk, discounted_return};

/// The MDP's table as a Python dict literal: `P[s][a] = [(p, s', r), ...]`, or with
/// `terminated` as Gymnasium's `P` has it, `[(p, s', r, terminated), ...]`.
pub(super) fn table(mdp: &Mdp, terminated: bool) -> String {
    let mut out = String::from("P = {\n");
    for s in 0..mdp.n_states() {
        out.push_str(&format!("    {s}: {{\n"));
        for a in 0..mdp.n_actions() {
            let outcomes: Vec<String> = mdp
                .outcomes(s, a)
                .iter()
                .map(|t| {
                    let end = if terminated {
                        format!(", {}", python_bool(t.terminated))
                    } else {
                        String::new()
                    };
                    format!(
                        "({}, {}, {}{end})",
                        float(t.probability),
                        t.next_state,
                        float(t.reward)
                    )
                })
                .collect();
            out.push_str(&format!("        {a}: [{}],\n", outcomes.join(", ")));
        }
        out.push_str("    },\n");
    }
    out.push('}');
    out
}

/// The values of the walk's template (`python/mdp.py`) for the random policy's first `steps`
/// moves with `seed`, and their discounted return with `gamma`.
pub fn values(seed: u64, steps: usize, gamma: f64) -> Vec<(&'static str, String)> {
    let mdp = Mdp::lesson();
    let initial: Vec<String> = mdp.initial().iter().map(|p| float(*p)).collect();
    vec![
        ("SEED", seed.to_string()),
        ("STEPS", steps.to_string()),
        ("GAMMA", float(gamma)),
        ("TABLE", table(&mdp, false)),
        ("INITIAL", format!("[{}]", initial.join(", "))),
    ]
}

/// What the walk's script prints, from the page's own model.
pub fn random_walk_output(seed: u64, steps: usize, gamma: f64) -> String {
    let mut walk = MdpWalk::new(seed);
    let mut out = String::new();
    for _ in 0..steps {
        walk.take_random();
    }
    for (t, m) in walk.moves.iter().enumerate() {
        out.push_str(&format!(
            "t {t}: s{} a{} -> s{}, reward {}\n",
            m.state,
            m.action,
            m.next_state,
            PythonFloat(m.reward)
        ));
    }
    let (total, _) = discounted_return(&walk.moves, gamma);
    out.push_str(&format!("Discounted return: {}\n", PythonFloat(total)));
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::python::script::Script;
    use crate::python::templates::MDP;

    #[test]
    fn the_table_is_the_cores_and_the_output_has_each_move() {
        let text = Script::fill(MDP.text, &values(1, 5, 0.9)).unwrap().text();
        assert!(
            text.contains("    1: {\n        0: [(0.7, 0, 5.0), (0.1, 1, 0.0), (0.2, 2, 0.0)],"),
            "{text}"
        );
        let out = random_walk_output(1, 5, 0.9);
        assert_eq!(out.lines().count(), 6);
        assert!(out.starts_with("t 0: s0 a"));
    }
}
