//! `--map` and `--slippery`: which FrozenLake the `frozenlake` subcommands play.

use clap::Args;
use icepole::env::frozen_lake::{FrozenLake, Map, MapError};

/// Which lake.
#[derive(Args, Debug)]
pub struct Lake {
    /// 4x4, 8x8, or comma-separated rows such as SFFF,FHFH,FFFH,HFFG.
    #[arg(long, default_value = "4x4", value_parser = parse_map)]
    map: Map,
    /// Slippery ice (each move goes astray with probability 2/3).
    #[arg(long)]
    slippery: bool,
}

impl Lake {
    pub(crate) fn env(&self) -> FrozenLake {
        FrozenLake::new(self.map.clone(), self.slippery)
    }
}

fn parse_map(text: &str) -> Result<Map, String> {
    match text {
        "4x4" => Ok(Map::four_by_four()),
        "8x8" => Ok(Map::eight_by_eight()),
        rows => rows.parse().map_err(|e: MapError| e.to_string()),
    }
}
