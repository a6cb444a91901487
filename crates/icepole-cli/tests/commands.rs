//! The command line's tests, one module per file beside this one, in a single test binary (one
//! build and one link instead of one per file).

#[path = "cartpole.rs"]
mod cartpole;
#[path = "cli.rs"]
mod cli;
#[path = "td_and_planning.rs"]
mod td_and_planning;
