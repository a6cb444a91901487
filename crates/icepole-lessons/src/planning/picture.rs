//! What the planning lesson's lake canvas shows: the tiles, V as a heat map with its numbers,
//! the policy as arrows, the state whose backup is worked out, and the states the last
//! improvement changed.

use icepole::env::frozen_lake::Tile;

/// Maps wider than this many columns get the heat map and arrows without numbers (the
/// numbers would be too small to read on a phone).
pub const MAX_COLS_WITH_NUMBERS: usize = 8;

/// Everything the value grid shows.
#[derive(Debug, Clone, PartialEq)]
pub struct ValuePicture {
    /// The tiles, row-major.
    pub tiles: Vec<Tile>,
    /// Columns of the map.
    pub cols: usize,
    /// `V(s)` per state.
    pub values: Vec<f64>,
    /// The smallest and largest value, for the colour scale (equal when V is flat).
    pub range: (f64, f64),
    /// The policy's action per state (FrozenLake's order), `None` where there is no arrow
    /// (terminal states, or before value iteration's first sweep).
    pub arrows: Vec<Option<usize>>,
    /// The state whose backup is worked out.
    pub selected: Option<usize>,
    /// The states whose action the last improvement changed.
    pub changed: Vec<usize>,
    /// Whether each cell prints its value.
    pub numbers: bool,
}

impl ValuePicture {
    /// Rows of the map.
    pub fn rows(&self) -> usize {
        self.tiles.len().div_ceil(self.cols.max(1))
    }

    /// Where `v` falls in the colour scale, in `[0, 1]` (0.5 when V is flat).
    pub fn shade(&self, v: f64) -> f64 {
        let (low, high) = self.range;
        if high - low > 1e-12 {
            ((v - low) / (high - low)).clamp(0.0, 1.0)
        } else {
            0.5
        }
    }
}

/// The smallest and largest of `values` that are finite, `(0, 0)` for none.
pub fn value_range(values: &[f64]) -> (f64, f64) {
    let finite = values.iter().copied().filter(|v| v.is_finite());
    let low = finite.clone().fold(f64::INFINITY, f64::min);
    let high = finite.fold(f64::NEG_INFINITY, f64::max);
    if low <= high { (low, high) } else { (0.0, 0.0) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shades_span_the_values_and_a_flat_map_sits_in_the_middle() {
        let mut p = ValuePicture {
            tiles: vec![Tile::Start, Tile::Goal],
            cols: 2,
            values: vec![0.0, 0.5],
            range: value_range(&[0.0, 0.5, f64::NAN]),
            arrows: vec![Some(2), None],
            selected: Some(0),
            changed: Vec::new(),
            numbers: true,
        };
        assert_eq!((p.rows(), p.range), (1, (0.0, 0.5)));
        assert_eq!((p.shade(0.0), p.shade(0.25), p.shade(2.0)), (0.0, 0.5, 1.0));
        p.range = (0.3, 0.3);
        assert_eq!(p.shade(0.3), 0.5);
        assert_eq!(value_range(&[]), (0.0, 0.0));
    }
}
