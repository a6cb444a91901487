//! The CartPole lesson: one episode after another, pushed by the learner or a random agent
//! ([`sim`]), the frame-by-frame plan of the lesson's canvas and chart ([`stage`]), its
//! prediction ([`prediction`]) and why a table cannot hold its Q-values ([`table_size`]).

pub mod prediction;
pub mod sim;
pub mod stage;
pub mod table_size;

/// The state drawn `alpha` of the way (0..=1) from `from` to `to`, so a 50 Hz simulation
/// looks smooth on a faster display.
pub fn interpolate(from: [f64; 4], to: [f64; 4], alpha: f64) -> [f64; 4] {
    let a = alpha.clamp(0.0, 1.0);
    core::array::from_fn(|i| from[i] + (to[i] - from[i]) * a)
}

#[cfg(test)]
mod tests {
    use super::interpolate;

    #[test]
    fn interpolation_is_clamped_to_the_two_states() {
        let (a, b) = ([0.0, 1.0, 0.1, -1.0], [1.0, 3.0, 0.3, 1.0]);
        assert_eq!(interpolate(a, b, 0.5), [0.5, 2.0, 0.2, 0.0]);
        assert_eq!(interpolate(a, b, 7.0), b);
        assert_eq!(interpolate(a, b, -1.0), a);
    }
}
