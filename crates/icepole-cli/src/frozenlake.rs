//! `icepole frozenlake table|render|qlearn|optimum`.

use std::io::Write;

use clap::{Args, Subcommand};
use icepole::agents::{
    QLearning, QLearningConfig, RandomAgent, RewardsLine, bucket_goal_counts, discounted,
    finite_horizon,
};
use icepole::env::Environment;
use icepole::env::frozen_lake::{Direction, Tile};
use icepole::limits::{EPISODES, HORIZON, RUNS, run_seeds};
use icepole::rng::Pcg64;
use rand_core::SeedableRng;
use serde_json::{Value, json};

use crate::counts::{within, within_usize};
use crate::lake::Lake;
use crate::output::{CliError, json_line, stdout};

/// The FrozenLake subcommands.
#[derive(Subcommand, Debug)]
pub enum FrozenlakeCommand {
    /// Print Gymnasium's transition table P as one JSON object: desc (the rows) and
    /// for each state and action the list of (probability, next state, reward, terminated).
    Table(Lake),
    /// Play one episode and print each frame as Gymnasium's ANSI render.
    Render(RenderArgs),
    /// Run the lesson's Q-learning and print its 10 bucket goal counts.
    Qlearn(QlearnArgs),
    /// Compute the optimal value of the start state and a greedy policy by value iteration.
    Optimum(OptimumArgs),
    /// Plan by value iteration or policy iteration, printing every sweep.
    Plan(crate::plan::PlanArgs),
}

/// Arguments of `render`.
#[derive(Args, Debug)]
pub struct RenderArgs {
    #[command(flatten)]
    lake: Lake,
    /// Seed for the environment and the policy.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Who acts.
    #[arg(long, value_enum, default_value_t = Policy::Random)]
    policy: Policy,
}

/// Who acts in `render`.
#[derive(clap::ValueEnum, Clone, Copy, Debug)]
pub enum Policy {
    /// Uniformly random actions.
    Random,
}

/// Arguments of `qlearn`.
#[derive(Args, Debug)]
pub struct QlearnArgs {
    #[command(flatten)]
    lake: Lake,
    /// Episodes per run, 1 to 100,000.
    #[arg(long, default_value_t = 2000, value_parser = within_usize(EPISODES))]
    episodes: usize,
    /// Learning rate, in (0, 1].
    #[arg(long, default_value_t = 0.1)]
    alpha: f64,
    /// Discount, from 0 to 1.
    #[arg(long, default_value_t = 0.95)]
    gamma: f64,
    /// Seed of the first run; run k uses seed + k.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Independent runs, 1 to 1000.
    #[arg(long, default_value_t = 1, value_parser = within(RUNS))]
    runs: u64,
    /// Write one JSON object per run: seed, goal_counts and returns.
    #[arg(long)]
    json: bool,
}

/// Arguments of `optimum`.
#[derive(Args, Debug)]
#[command(group = clap::ArgGroup::new("objective").required(true).args(["horizon", "gamma"]))]
pub struct OptimumArgs {
    #[command(flatten)]
    lake: Lake,
    /// Finite horizon in steps, undiscounted (the time limit: 100 for 4x4, 200 for 8x8), 1 to
    /// 10,000.
    #[arg(long, value_parser = within_usize(HORIZON))]
    horizon: Option<usize>,
    /// Discount in (0, 1], no time limit.
    #[arg(long)]
    gamma: Option<f64>,
    /// Write one JSON object: value (of the start state) and policy.
    #[arg(long)]
    json: bool,
}

/// Runs a FrozenLake subcommand.
pub fn run(command: FrozenlakeCommand) -> Result<(), CliError> {
    match command {
        FrozenlakeCommand::Table(lake) => table(&lake),
        FrozenlakeCommand::Render(args) => render(&args),
        FrozenlakeCommand::Qlearn(args) => qlearn(&args),
        FrozenlakeCommand::Optimum(args) => optimum(&args),
        FrozenlakeCommand::Plan(args) => crate::plan::run(&args),
    }
}

fn table(lake: &Lake) -> Result<(), CliError> {
    let env = lake.env();
    let table = crate::table_json::transition_table(env.mdp());
    let desc = Value::from(env.map().row_strings());
    let mut out = stdout();
    writeln!(out, "{{\"desc\":{desc},\"P\":{table}}}")?;
    out.flush()?;
    Ok(())
}

fn render(args: &RenderArgs) -> Result<(), CliError> {
    let Policy::Random = args.policy;
    let mut env = args.lake.env().with_time_limit();
    let mut rng = Pcg64::seed_from_u64(args.seed);
    env.reset(&mut rng);
    let mut out = stdout();
    write!(out, "{}", env.inner().render_ansi())?;
    let mut steps = 0;
    let ending = loop {
        let Some(action) = RandomAgent.act(&env, &mut rng) else {
            break "no actions";
        };
        let step = env.step(action, &mut rng);
        steps += 1;
        write!(out, "{}", env.inner().render_ansi())?;
        let tile = env.inner().map().tiles()[step.observation];
        if step.terminated {
            break if tile == Tile::Goal {
                "reached the goal"
            } else {
                "fell into a hole"
            };
        }
        if step.truncated {
            break "hit the time limit";
        }
    };
    writeln!(out, "Episode over after {steps} steps: {ending}.")?;
    out.flush()?;
    Ok(())
}

fn qlearn(args: &QlearnArgs) -> Result<(), CliError> {
    let config = QLearningConfig {
        alpha: args.alpha,
        gamma: args.gamma,
        episodes: args.episodes,
        ..QLearningConfig::lesson()
    };
    config.validate().map_err(CliError::usage)?;
    // Every seed is checked before the first run prints anything.
    let seeds = run_seeds(args.seed, args.runs).map_err(CliError::usage)?;
    let mut out = stdout();
    let mut totals = [0usize; 10];
    for seed in seeds {
        let env = args.lake.env().with_time_limit();
        let mut run = QLearning::new(env, config).map_err(CliError::usage)?;
        run.run(&mut Pcg64::seed_from_u64(seed));
        let counts = bucket_goal_counts(run.returns(), 10);
        for (total, count) in totals.iter_mut().zip(&counts) {
            *total += count;
        }
        if args.json {
            let line = json!({"seed": seed, "goal_counts": counts, "returns": run.returns()});
            json_line(&mut out, &line)?;
        } else {
            writeln!(out, "{}", RewardsLine(&counts))?;
        }
    }
    if !args.json && args.runs > 1 {
        let means: Vec<String> = totals
            .iter()
            .map(|t| format!("{:.1}", *t as f64 / args.runs as f64))
            .collect();
        writeln!(out, "Mean over {} runs: [{}]", args.runs, means.join(", "))?;
    }
    out.flush()?;
    Ok(())
}

fn optimum(args: &OptimumArgs) -> Result<(), CliError> {
    let env = args.lake.env();
    let (solution, objective) = match (args.horizon, args.gamma) {
        (Some(horizon), _) => (
            finite_horizon(env.mdp(), horizon),
            format!("within {horizon} steps, undiscounted"),
        ),
        (None, Some(gamma)) => (
            discounted(env.mdp(), gamma).map_err(CliError::usage)?,
            format!("discounted by {gamma}, no time limit"),
        ),
        (None, None) => return Err(CliError::usage("give --horizon H or --gamma G")),
    };
    let value = solution.start_value(env.mdp());
    let mut out = stdout();
    if args.json {
        json_line(
            &mut out,
            &json!({"value": value, "policy": solution.policy}),
        )?;
    } else {
        writeln!(
            out,
            "Optimal value of the start state ({objective}): {value:.6}"
        )?;
        writeln!(
            out,
            "Greedy policy (lowest action on ties; H hole, G goal):"
        )?;
        let map = env.map();
        for row in 0..map.rows() {
            let line: String = (0..map.cols())
                .map(|col| {
                    let s = row * map.cols() + col;
                    match map.tiles()[s] {
                        Tile::Hole => 'H',
                        Tile::Goal => 'G',
                        _ => match Direction::try_from(solution.policy[s]) {
                            Ok(Direction::Left) => '<',
                            Ok(Direction::Down) => 'v',
                            Ok(Direction::Right) => '>',
                            Ok(Direction::Up) => '^',
                            Err(_) => '?',
                        },
                    }
                })
                .collect();
            writeln!(out, "  {line}")?;
        }
        writeln!(
            out,
            "Policy as actions (0 Left, 1 Down, 2 Right, 3 Up): {:?}",
            solution.policy
        )?;
    }
    out.flush()?;
    Ok(())
}
