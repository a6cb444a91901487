//! `icepole mdp optimum`: value iteration on the lesson's three-state MDP.

use std::io::Write;

use clap::{Args, Subcommand};
use icepole::agents::discounted;
use icepole::mdp::Mdp;
use serde_json::json;

use crate::output::{CliError, json_line, stdout};

/// The MDP subcommands.
#[derive(Subcommand, Debug)]
pub enum MdpCommand {
    /// Optimal values and greedy policy of the lesson's three-state MDP (s0, s1, s2; a0, a1).
    Optimum(OptimumArgs),
}

/// Arguments of `mdp optimum`.
#[derive(Args, Debug)]
pub struct OptimumArgs {
    /// Discount in (0, 1). The MDP never ends, so 1 has no finite answer.
    #[arg(long, default_value_t = 0.95)]
    gamma: f64,
    /// Write one JSON object: gamma, value (of s0), values and policy.
    #[arg(long)]
    json: bool,
}

/// Runs an MDP subcommand.
pub fn run(command: MdpCommand) -> Result<(), CliError> {
    let MdpCommand::Optimum(args) = command;
    if !(args.gamma > 0.0 && args.gamma < 1.0) {
        return Err(CliError::usage(format!(
            "gamma must be in (0, 1) for this never-ending MDP, not {}",
            args.gamma
        )));
    }
    let mdp = Mdp::lesson();
    let solution = discounted(&mdp, args.gamma).map_err(CliError::usage)?;
    let value = solution.start_value(&mdp);
    let mut out = stdout();
    if args.json {
        let line = json!({"gamma": args.gamma, "value": value, "values": solution.values, "policy": solution.policy});
        json_line(&mut out, &line)?;
    } else {
        writeln!(out, "Optimal values with gamma = {}:", args.gamma)?;
        for (s, (v, a)) in solution.values.iter().zip(&solution.policy).enumerate() {
            writeln!(out, "  V(s{s}) = {v:.6}   best action a{a}")?;
        }
    }
    out.flush()?;
    Ok(())
}
