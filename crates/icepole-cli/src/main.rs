//! `icepole`: the command line that reproduces the lesson's numbers.
use clap::Parser;

/// Reproduces icepole's lessons from the command line.
#[derive(Parser, Debug)]
#[command(name = "icepole", version, about)]
struct Cli {}

fn main() {
    let _cli = Cli::parse();
}
