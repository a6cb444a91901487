//! `icepole`: the command line that reproduces the lesson's numbers.
//!
//! Text for people by default; `--json` writes one JSON object per line for scripts. A bad
//! argument exits with status 2 and a one-line reason on standard error.

mod cartpole;
mod cliffwalking;
mod counts;
mod frozenlake;
mod lake;
mod mdp;
mod output;
mod parallel_runs;
mod plan;
mod table_json;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

use output::CliError;

/// Reproduces icepole's lessons from the command line.
#[derive(Parser, Debug)]
#[command(name = "icepole", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// FrozenLake: the transition table, a rendered episode, Q-learning, the optimum, planning.
    #[command(subcommand)]
    Frozenlake(frozenlake::FrozenlakeCommand),
    /// CartPole: step it by hand, a random agent, DQN.
    #[command(subcommand)]
    Cartpole(cartpole::CartpoleCommand),
    /// The lesson's three-state MDP.
    #[command(subcommand)]
    Mdp(mdp::MdpCommand),
    /// CliffWalking: Q-learning, SARSA and Expected SARSA; the transition table.
    #[command(subcommand)]
    Cliffwalking(cliffwalking::CliffwalkingCommand),
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        // Help and version go to stdout in full; real errors become one line.
        Err(error) if !error.use_stderr() => error.exit(),
        Err(error) => return CliError::usage(reason(&error)).report(),
    };
    let result = match cli.command {
        Command::Frozenlake(command) => frozenlake::run(command),
        Command::Cartpole(command) => cartpole::run(command),
        Command::Mdp(command) => mdp::run(command),
        Command::Cliffwalking(command) => cliffwalking::run(command),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => error.report(),
    }
}

/// The one-line reason for a parse error. A value that failed its check is quoted shortened,
/// so that a 100,000-character map does not make a 100,000-character line.
fn reason(error: &clap::Error) -> String {
    use clap::error::{ContextKind, ContextValue, ErrorKind};
    use std::error::Error;
    let context = (
        error.get(ContextKind::InvalidArg),
        error.get(ContextKind::InvalidValue),
        error.source(),
    );
    match (error.kind(), context) {
        (
            ErrorKind::ValueValidation,
            (Some(ContextValue::String(arg)), Some(ContextValue::String(value)), Some(why)),
        ) => format!("invalid value {} for '{arg}': {why}", shortened(value)),
        _ => one_line(&error.render().to_string()),
    }
}

/// `value` in quotes, its first 40 characters and its length if it is longer than 60.
fn shortened(value: &str) -> String {
    let length = value.chars().count();
    if length <= 60 {
        return format!("'{value}'");
    }
    let start: String = value.chars().take(40).collect();
    format!("'{start}...' ({length} characters)")
}

/// Clap's message up to its first blank line (the usage hint after it is dropped), as one
/// line without its `error: ` prefix.
fn one_line(message: &str) -> String {
    let reason = message.split("\n\n").next().unwrap_or(message);
    let words: Vec<&str> = reason.split_whitespace().collect();
    words.join(" ").trim_start_matches("error: ").to_string()
}
