//! `icepole frozenlake plan`: value iteration or policy iteration on a FrozenLake map, one line
//! per sweep.

use std::io::Write;

use clap::{Args, ValueEnum};
use icepole::agents::planning::{PolicyIteration, PolicyStep, ValueIteration, WORK_BUDGET};
use icepole::env::frozen_lake::{Direction, Map, Tile};
use serde_json::{Value, json};

use crate::lake::Lake;
use crate::output::{CliError, json_line, stdout};

/// The planning method.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Value iteration: every sweep backs up the best action.
    Value,
    /// Policy iteration from "always Left": evaluation sweeps, then an improvement, until the
    /// policy stops changing.
    Policy,
}

/// Arguments of `frozenlake plan`.
#[derive(Args, Debug)]
pub struct PlanArgs {
    #[command(flatten)]
    lake: Lake,
    /// The planning method.
    #[arg(long, value_enum)]
    method: Method,
    /// Discount, from 0 to 1 (1 works: every FrozenLake episode can end).
    #[arg(long, default_value_t = 0.95)]
    gamma: f64,
    /// One JSON object per sweep, {"sweep","delta","value_start","policy"} (policy iteration
    /// adds "phase": "evaluate", or "improve" with "changed"), then a summary object with
    /// "done" ("converged", "stable" or "budget"), "sweeps", "value_start", "values", "policy".
    #[arg(long)]
    json: bool,
}

/// Runs `frozenlake plan`.
pub fn run(args: &PlanArgs) -> Result<(), CliError> {
    if !(0.0..=1.0).contains(&args.gamma) {
        return Err(CliError::usage(format!(
            "gamma must be from 0 to 1, not {}",
            args.gamma
        )));
    }
    let env = args.lake.env();
    let mut out = stdout();
    let map = env.map();
    match args.method {
        Method::Value => {
            let planner = ValueIteration::new(env.mdp(), args.gamma).map_err(CliError::usage)?;
            value_iteration(planner, map, args.json, &mut out)?;
        }
        Method::Policy => {
            let start = vec![Direction::Left.index(); map.len()];
            let planner =
                PolicyIteration::new(env.mdp(), args.gamma, start).map_err(CliError::usage)?;
            policy_iteration(planner, map, args.json, &mut out)?;
        }
    }
    out.flush()?;
    Ok(())
}

fn value_iteration(
    mut planner: ValueIteration,
    map: &Map,
    json: bool,
    out: &mut impl Write,
) -> Result<(), CliError> {
    if !json {
        writeln!(out, "Value iteration, gamma {}:", planner.gamma())?;
    }
    for sweep in planner.by_ref() {
        if json {
            let line = json!({"sweep": sweep.sweep, "delta": sweep.delta,
                              "value_start": sweep.start_value, "policy": sweep.policy});
            json_line(out, &line)?;
        } else {
            writeln!(
                out,
                "sweep {:>5}  largest change {:.3e}  V(start) {:.6}  {}",
                sweep.sweep,
                sweep.delta,
                sweep.start_value,
                arrows(map, &sweep.policy)
            )?;
        }
    }
    let done = if planner.is_converged() {
        "converged"
    } else {
        "budget"
    };
    let policy = planner.greedy_policy();
    let outcome = Outcome {
        done,
        sweeps: planner.sweeps(),
        value_start: planner.start_value(),
        values: planner.values(),
        policy: &policy,
    };
    summary(out, json, &outcome, map)
}

fn policy_iteration(
    mut planner: PolicyIteration,
    map: &Map,
    json: bool,
    out: &mut impl Write,
) -> Result<(), CliError> {
    if !json {
        writeln!(out, "Policy iteration from \"always Left\":")?;
    }
    while let Some(step) = planner.step() {
        let policy = planner.policy().to_vec();
        let value_start = planner.start_value();
        match (&step, json) {
            (PolicyStep::Evaluated { sweep, delta }, true) => {
                let line = json!({"sweep": sweep, "phase": "evaluate", "delta": delta,
                                  "value_start": value_start, "policy": policy});
                json_line(out, &line)?;
            }
            (PolicyStep::Evaluated { sweep, delta }, false) => writeln!(
                out,
                "sweep {sweep:>5}  evaluate  largest change {delta:.3e}  V(start) {value_start:.6}"
            )?,
            (PolicyStep::Improved { changed }, true) => {
                let line = json!({"sweep": planner.sweeps(), "phase": "improve",
                                  "delta": Value::Null, "changed": changed,
                                  "value_start": value_start, "policy": policy});
                json_line(out, &line)?;
            }
            (PolicyStep::Improved { changed }, false) => {
                let states = if changed.len() == 1 {
                    "state"
                } else {
                    "states"
                };
                writeln!(
                    out,
                    "             improve   {} {states} changed: {}",
                    changed.len(),
                    arrows(map, &policy)
                )?
            }
            (PolicyStep::Stable | PolicyStep::Endless(_), _) => {}
        }
    }
    let done = if planner.is_stable() {
        "stable"
    } else {
        "budget"
    };
    let outcome = Outcome {
        done,
        sweeps: planner.sweeps(),
        value_start: planner.start_value(),
        values: planner.values(),
        policy: planner.policy(),
    };
    summary(out, json, &outcome, map)
}

/// Where a planner ended.
struct Outcome<'a> {
    /// "converged", "stable" or "budget".
    done: &'static str,
    sweeps: usize,
    value_start: f64,
    values: &'a [f64],
    policy: &'a [usize],
}

fn summary(
    out: &mut impl Write,
    json: bool,
    outcome: &Outcome<'_>,
    map: &Map,
) -> Result<(), CliError> {
    let Outcome {
        done,
        sweeps,
        value_start,
        values,
        policy,
    } = *outcome;
    if json {
        let line = json!({"done": done, "sweeps": sweeps, "value_start": value_start,
                          "values": values, "policy": policy});
        return json_line(out, &line);
    }
    match done {
        "converged" => writeln!(out, "Converged after {sweeps} sweeps.")?,
        "stable" => writeln!(
            out,
            "The policy is stable after {sweeps} evaluation sweeps: it is optimal."
        )?,
        _ => writeln!(
            out,
            "Not converged after {sweeps} sweeps (the budget of {WORK_BUDGET} outcome \
             backups); the estimate so far:"
        )?,
    }
    writeln!(out, "V(start) = {value_start:.6}")?;
    writeln!(out, "Greedy policy (H hole, G goal):")?;
    for row in arrows(map, policy).split(' ') {
        writeln!(out, "  {row}")?;
    }
    Ok(())
}

/// The policy as arrows, one row of the map after another, rows separated by a space.
fn arrows(map: &Map, policy: &[usize]) -> String {
    let cells: Vec<char> = map
        .tiles()
        .iter()
        .zip(policy)
        .map(|(tile, &action)| match tile {
            Tile::Hole => 'H',
            Tile::Goal => 'G',
            _ => match Direction::try_from(action) {
                Ok(Direction::Left) => '<',
                Ok(Direction::Down) => 'v',
                Ok(Direction::Right) => '>',
                Ok(Direction::Up) => '^',
                Err(_) => '?',
            },
        })
        .collect();
    cells
        .chunks(map.cols())
        .map(|row| row.iter().collect::<String>())
        .collect::<Vec<_>>()
        .join(" ")
}
