//! Which FrozenLake map a run uses, as the URL names it, and the map it builds.

use icepole::env::frozen_lake::Map;
use icepole::limits::MAX_MAP_TEXT_LEN;
use icepole::rng::Pcg64;
use rand_core::SeedableRng;

/// Which FrozenLake map to use.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum MapChoice {
    /// Gymnasium's 4x4 map.
    FourByFour,
    /// Gymnasium's 8x8 map.
    EightByEight,
    /// A random 8x8 map with a path to the goal, drawn from the run's seed.
    Random,
    /// A map typed in by the learner, rows separated by commas (`SFFF,FHFH,FFFH,HFFG`).
    Rows(String),
}

impl MapChoice {
    /// The value of `map=` in the URL.
    pub fn to_query(&self) -> String {
        match self {
            MapChoice::FourByFour => "4x4".into(),
            MapChoice::EightByEight => "8x8".into(),
            MapChoice::Random => "random".into(),
            MapChoice::Rows(rows) => rows.clone(),
        }
    }

    /// Reads `map=`. Typed rows are checked here only for their characters and their length
    /// (at most [`MAX_MAP_TEXT_LEN`], the typed field's limit too); the core checks the rest
    /// (rectangular, within the size limits, one start, one goal) when the map is built.
    pub fn from_query(value: &str) -> Option<MapChoice> {
        match value {
            "4x4" => Some(MapChoice::FourByFour),
            "8x8" => Some(MapChoice::EightByEight),
            "random" => Some(MapChoice::Random),
            rows if !rows.is_empty()
                && rows.len() <= MAX_MAP_TEXT_LEN
                && rows
                    .chars()
                    .all(|c| matches!(c, 'S' | 'F' | 'H' | 'G' | ',')) =>
            {
                Some(MapChoice::Rows(rows.to_string()))
            }
            _ => None,
        }
    }

    /// The map this choice names: random maps are drawn from `seed`, typed ones are checked
    /// by the core, whose message says what is wrong.
    pub fn build(&self, seed: u64) -> Result<Map, String> {
        match self {
            MapChoice::FourByFour => Ok(Map::four_by_four()),
            MapChoice::EightByEight => Ok(Map::eight_by_eight()),
            MapChoice::Random => {
                let mut rng = Pcg64::seed_from_u64(seed);
                Map::random(RANDOM_MAP.0, RANDOM_MAP.1, &mut rng).map_err(|e| e.to_string())
            }
            MapChoice::Rows(rows) => rows.parse::<Map>().map_err(|e| e.to_string()),
        }
    }

    /// The map this choice names, or the 4x4 map and the core's reason when it cannot be
    /// built (a link with a broken map still opens a lesson).
    pub fn build_or_default(&self, seed: u64) -> (Map, Option<String>) {
        match self.build(seed) {
            Ok(map) => (map, None),
            Err(reason) => (Map::four_by_four(), Some(reason)),
        }
    }
}

/// Size and frozen-tile chance of a random map (Gymnasium's `generate_random_map` defaults
/// are 8 and 0.8).
pub const RANDOM_MAP: (usize, f64) = (8, 0.8);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn typed_maps_give_the_cores_message() {
        let err = MapChoice::Rows("SFF,FG".into()).build(0).unwrap_err();
        assert!(err.contains("rectangular"), "{err}");
        assert!(
            MapChoice::Rows("SFFF,FHFH,FFFH,HFFG".into())
                .build(0)
                .is_ok()
        );
        let (map, reason) = MapChoice::Rows("SFF,FG".into()).build_or_default(0);
        assert_eq!((map, reason.is_some()), (Map::four_by_four(), true));
    }

    #[test]
    fn random_maps_follow_the_seed() {
        let a = MapChoice::Random.build(7).unwrap();
        assert_eq!(a, MapChoice::Random.build(7).unwrap());
        assert_eq!(a.rows(), 8);
    }
}
