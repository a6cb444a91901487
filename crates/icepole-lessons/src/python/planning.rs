//! The Planning lesson in Python: value iteration and policy iteration on Gymnasium's own
//! FrozenLake table (`env.unwrapped.P`), or on the three-state MDP written out as a dict in
//! the same shape. Neither planner draws a random number, and the script adds each backup's
//! outcomes in the table's order as the core does, so it prints the page's numbers exactly:
//! every sweep's largest change, how the run ended, V and the policy.

use icepole::agents::dqn::PythonFloat;
use icepole::mdp::Mdp;

use super::script::{Tag, float, python_bool, quoted};
use crate::planning::Problem;
use crate::planning::backup::value_text;
use crate::planning::session::{Outcome, Session};
use crate::planning::status::change_text;
use crate::settings::{MapChoice, PlanMethod, PlanProblem, Settings};

/// The model's lines for the lake: Gymnasium builds the table from the map's rows (the
/// script imports `gymnasium as gym` at its top).
fn lake_model(rows: &str, slippery: bool) -> String {
    let desc: Vec<String> = rows.split(',').map(quoted).collect();
    format!(
        "env = gym.make(\"FrozenLake-v1\", desc=[{}], is_slippery={})\n\
         P = env.unwrapped.P  # Gymnasium's own table\n\
         START = int(np.argmax(env.unwrapped.initial_state_distrib))  # the S tile",
        desc.join(", "),
        python_bool(slippery)
    )
}

/// The model's lines for the three-state MDP: its table written out as a dict of the shape
/// Gymnasium's `P` has.
fn mdp_model(mdp: &Mdp) -> String {
    format!(
        "# The first lesson's MDP, written out: it never ends, so terminated is always False.\n{}\nSTART = 0",
        super::mdp::table(mdp, true)
    )
}

/// The values of the template (`python/planning.py`) for `method` on `problem` with `gamma`.
pub fn values(problem: &Problem, method: PlanMethod, gamma: f64) -> Vec<(&'static str, String)> {
    let (model, imports, needs) = match problem {
        Problem::Lake { map, slippery } => (
            lake_model(&map.to_string(), *slippery),
            "import gymnasium as gym",
            "pip install gymnasium numpy",
        ),
        Problem::ThreeState => (mdp_model(&problem.mdp()), "", "pip install numpy"),
    };
    vec![
        (
            "SETTINGS",
            format!(
                "{} on {}, gamma {gamma}",
                method.title().to_ascii_lowercase(),
                problem.describe()
            ),
        ),
        ("NEEDS", needs.to_string()),
        ("IMPORTS", imports.to_string()),
        ("MODEL", model),
        ("METHOD", quoted(method.id())),
        ("GAMMA", float(gamma)),
    ]
}

/// The download's name: the method, the problem and the discount, plus the seed only where it
/// drew the map (a random one).
pub fn file_name(s: &Settings) -> String {
    let problem = match (s.problem, &s.map) {
        (PlanProblem::Mdp, _) => "mdp".to_string(),
        (PlanProblem::Lake, map) => {
            let map = match map {
                MapChoice::FourByFour => "4x4".to_string(),
                MapChoice::EightByEight => "8x8".to_string(),
                MapChoice::Random => format!("random-map-seed-{}", s.seed),
                MapChoice::Rows(_) => "typed-map".to_string(),
            };
            format!("{map}-{}", if s.slippery { "slippery" } else { "firm" })
        }
    };
    format!(
        "icepole-planning-{}-{problem}-gamma-{}.py",
        s.method.id(),
        s.gamma
    )
}

/// A list of floats as Python prints it.
fn python_list(values: &[f64]) -> String {
    let items: Vec<String> = values.iter().map(|v| PythonFloat(*v).to_string()).collect();
    format!("[{}]", items.join(", "))
}

/// What the script prints, from the page's own [`Session`] run to its end.
pub fn output(problem: &Problem, method: PlanMethod, gamma: f64) -> String {
    let mut session = Session::new(problem.clone(), method, gamma);
    let mut out = String::new();
    let (mut sweeps, mut improvements) = (0, 0);
    while session.step() {
        for p in &session.deltas()[sweeps..] {
            out.push_str(&format!(
                "sweep {}: largest change {}\n",
                p.sweep,
                PythonFloat(p.delta)
            ));
        }
        for i in &session.improvements()[improvements..] {
            out.push_str(&format!(
                "improvement {}: changed {}\n",
                i.number,
                state_list(&i.changed)
            ));
        }
        (sweeps, improvements) = (session.deltas().len(), session.improvements().len());
    }
    let n = session.sweeps();
    out.push_str(&match session.outcome() {
        Outcome::Refused(_) if n == 0 => {
            "refused: with gamma = 1 the sum of rewards has no end here\n".to_string()
        }
        Outcome::Refused(_) => {
            "stopped: with gamma = 1 the improved policy's sum of rewards has no end\n".into()
        }
        Outcome::Converged => format!("converged after {n} sweeps\n"),
        Outcome::Stable => format!("stable after {n} sweeps and {improvements} improvements\n"),
        Outcome::OutOfBudget | Outcome::Running => {
            format!("out of budget after {n} sweeps: V is an estimate\n")
        }
    });
    out.push_str(&format!("V: {}\n", python_list(&session.values())));
    out.push_str(&match session.policy() {
        Some(p) => format!("policy: {}\n", state_list(&p)),
        None => "policy: None\n".to_string(),
    });
    out
}

/// `[2, 5]`: states as Python prints a list of them.
fn state_list(states: &[usize]) -> String {
    let items: Vec<String> = states.iter().map(usize::to_string).collect();
    format!("[{}]", items.join(", "))
}

/// `[0.1234, 0.5]`: values as the page prints them.
fn value_list(values: &[f64]) -> String {
    let items: Vec<String> = values.iter().map(|v| value_text(*v)).collect();
    format!("[{}]", items.join(", "))
}

/// The line the code panel lights for what the page did last, and the values it touched for
/// `state` (the state whose backup the page shows). `picked` says the learner has picked that
/// state since the last step: the panel then shows the backup the next sweep makes there.
pub fn live(session: &Session, state: usize, picked: bool) -> (Tag, Vec<(String, String)>) {
    let pair = |name: &str, value: String| (name.to_string(), value);
    let values = session.values();
    let v = values.get(state).copied().unwrap_or(0.0);
    let q_now = || {
        session
            .explain(state)
            .map(|cell| value_list(&cell.actions.iter().map(|a| a.q).collect::<Vec<_>>()))
    };
    let sweeps = session.sweeps();
    let delta = session.deltas().last().map_or(0.0, |p| p.delta);
    let improved = session
        .improvements()
        .last()
        .filter(|i| i.after_sweep == sweeps && session.method() == PlanMethod::Policy);
    if let Outcome::Refused(_) = session.outcome()
        && sweeps == 0
    {
        return (Tag::Reset, vec![pair("V", "0 everywhere (refused)".into())]);
    }
    if picked && *session.outcome() == Outcome::Running {
        let mut out = vec![pair("s", state.to_string())];
        if let Some(q) = q_now() {
            out.push(pair("q", q));
        }
        return (Tag::Backup, out);
    }
    if sweeps == 0 && improved.is_none() {
        return (Tag::Reset, vec![pair("V", "0 everywhere".into())]);
    }
    let policy_action = session.policy().and_then(|p| p.get(state).copied());
    match (session.method(), improved) {
        (PlanMethod::Value, _) => {
            let mut out = vec![
                pair("sweep", sweeps.to_string()),
                pair("delta", change_text(delta)),
                pair("s", state.to_string()),
            ];
            if let Some(q) = session.last_q(state) {
                out.push(pair("q", value_list(&q)));
            }
            out.push(pair("V[s]", value_text(v)));
            (Tag::Sweep, out)
        }
        (PlanMethod::Policy, Some(i)) => {
            let mut out = vec![
                pair("improvement", i.number.to_string()),
                pair("changed", state_list(&i.changed)),
                pair("s", state.to_string()),
            ];
            if let Some(q) = q_now() {
                out.push(pair("q", q));
            }
            if let Some(a) = policy_action {
                out.push(pair("policy[s]", a.to_string()));
            }
            (Tag::Improve, out)
        }
        (PlanMethod::Policy, None) => {
            let mut out = vec![
                pair("sweep", sweeps.to_string()),
                pair("delta", change_text(delta)),
                pair("s", state.to_string()),
            ];
            if let Some(a) = policy_action {
                out.push(pair("policy[s]", a.to_string()));
            }
            out.push(pair("V[s]", value_text(v)));
            (Tag::Evaluate, out)
        }
    }
}

#[cfg(test)]
mod tests {

    use super::*;
    use crate::python::script::Script;
    use crate::python::templates::PLANNING;

    #[test]
    fn the_template_fills_with_the_model_and_each_step_has_its_line() {
        let script = Script::fill(
            PLANNING.text,
            &values(&Problem::four_by_four(true), PlanMethod::Value, 0.95),
        )
        .unwrap();
        let text = script.text();
        assert!(text.contains(
            "env = gym.make(\"FrozenLake-v1\", desc=[\"SFFF\", \"FHFH\", \"FFFH\", \"HFFG\"], is_slippery=True)\n"
        ), "{text}");
        assert!(text.contains("METHOD = \"value\"  # \"value\" or \"policy\"\nGAMMA = 0.95\n"));
        assert!(
            text.contains("Settings: value iteration on the 4 x 4 lake, slippery, gamma 0.95.")
        );
        for (tag, code) in [
            (Tag::Reset, "V = np.zeros(n_states)"),
            (Tag::Sweep, "value_iteration_sweep(V)"),
            (Tag::Backup, "q = [backup(V, s, a)"),
            (Tag::Evaluate, "evaluation_sweep(V, policy)"),
            (Tag::Improve, "improve(V, policy)"),
            (Tag::Summary, "print(\"V:\""),
        ] {
            let line = &script.lines[script.line_of(tag).unwrap()].text;
            assert!(line.contains(code), "{tag:?}: {line}");
        }
        let mdp = Script::fill(
            PLANNING.text,
            &values(&Problem::ThreeState, PlanMethod::Policy, 0.9),
        )
        .unwrap()
        .text();
        assert!(
            mdp.contains("    1: {\n        0: [(0.7, 0, 5.0, False), (0.1, 1, 0.0, False), (0.2, 2, 0.0, False)],"),
            "{mdp}"
        );
        assert!(!mdp.contains("gymnasium"), "the MDP needs NumPy only");
    }

    #[test]
    fn the_output_is_the_sessions_run() {
        let out = output(&Problem::four_by_four(true), PlanMethod::Value, 0.95);
        let mut session = Session::new(Problem::four_by_four(true), PlanMethod::Value, 0.95);
        session.run(|| true);
        let lines: Vec<&str> = out.lines().collect();
        assert_eq!(lines.len(), session.sweeps() + 3);
        // Beside the goal, Down slips Right into it with Gymnasium's (1 - 1/3) / 2, a hair
        // above the 1/3 of going there on purpose.
        assert_eq!(lines[0], "sweep 1: largest change 0.33333333333333337");
        assert_eq!(
            lines[session.sweeps()],
            format!("converged after {} sweeps", session.sweeps())
        );
        assert!(lines.last().unwrap().starts_with("policy: [0, 3, "));
        let out = output(&Problem::four_by_four(false), PlanMethod::Policy, 0.9);
        assert!(out.contains("improvement 1: changed ["), "{out}");
        assert!(out.contains("\nstable after "), "{out}");
        assert!(output(&Problem::ThreeState, PlanMethod::Value, 1.0).starts_with("refused: "));
        let stopped = output(&Problem::ThreeState, PlanMethod::Policy, 1.0);
        assert!(stopped.contains("\nstopped: "), "{stopped}");
        assert!(stopped.ends_with("policy: [0, 0, 0]\n"), "{stopped}");
    }

    #[test]
    fn the_panel_follows_each_kind_of_step() {
        let mut s = Session::new(Problem::four_by_four(true), PlanMethod::Value, 0.95);
        assert_eq!(live(&s, 14, false).0, Tag::Reset);
        for _ in 0..3 {
            s.step();
        }
        let (tag, values) = live(&s, 14, false);
        assert_eq!(tag, Tag::Sweep);
        let q = s.last_q(14).unwrap();
        let best = q.iter().copied().fold(f64::MIN, f64::max);
        assert_eq!(
            best,
            s.values()[14],
            "the sweep's new value is its largest q"
        );
        assert_eq!(values[0], ("sweep".into(), "3".into()));
        assert_eq!(values[3], ("q".into(), value_list(&q)));
        assert_eq!(values[4], ("V[s]".into(), value_text(best)));
        let (tag, values) = live(&s, 14, true);
        assert_eq!(tag, Tag::Backup);
        let next: Vec<f64> = s.explain(14).unwrap().actions.iter().map(|a| a.q).collect();
        assert_eq!(values[1].1, value_list(&next));

        let mut s = Session::new(Problem::four_by_four(false), PlanMethod::Policy, 0.9);
        s.step();
        assert_eq!(live(&s, 0, false).0, Tag::Evaluate);
        while s.improvements().is_empty() {
            s.step();
        }
        let (tag, values) = live(&s, 0, false);
        assert_eq!(tag, Tag::Improve);
        assert_eq!(
            values[1].1,
            format!("{:?}", s.improvements()[0].changed),
            "{values:?}"
        );
    }

    #[test]
    fn the_file_name_says_what_was_planned() {
        let mut s = Settings {
            gamma: 0.9,
            ..Settings::default()
        };
        s.problem = PlanProblem::Lake;
        s.method = PlanMethod::Policy;
        s.map = MapChoice::EightByEight;
        s.slippery = true;
        assert_eq!(
            file_name(&s),
            "icepole-planning-policy-8x8-slippery-gamma-0.9.py"
        );
        s.map = MapChoice::Random;
        s.seed = 4;
        s.slippery = false;
        assert!(file_name(&s).contains("-random-map-seed-4-firm-"));
        s.problem = PlanProblem::Mdp;
        assert_eq!(file_name(&s), "icepole-planning-policy-mdp-gamma-0.9.py");
    }
}
