//! Steps at a chosen rate: each frame owes `elapsed x rate` steps, carried over in fractions,
//! so 20 steps a second stay 20 on a 60 Hz display and on a 144 Hz one.

/// The longest gap between two frames that is caught up on (ms): a tab coming back from the
/// background does not replay seconds of steps at once.
const MAX_GAP_MS: f64 = 250.0;

/// Hands out whole steps at `per_second`.
#[derive(Debug, Clone, PartialEq)]
pub struct Pacer {
    per_second: f64,
    last: Option<f64>,
    owed: f64,
}

impl Pacer {
    /// A pacer for `per_second` steps a second. The first frame gets one step at once, so
    /// pressing Play answers without waiting a step's length.
    pub fn new(per_second: f64) -> Pacer {
        Pacer {
            per_second: per_second.max(0.0),
            last: None,
            owed: 1.0,
        }
    }

    /// The steps per second it hands out.
    pub fn per_second(&self) -> f64 {
        self.per_second
    }

    /// The whole steps due at `timestamp` (ms), at most `cap`.
    pub fn due(&mut self, timestamp: f64, cap: usize) -> usize {
        let elapsed = self
            .last
            .map_or(0.0, |last| (timestamp - last).clamp(0.0, MAX_GAP_MS));
        self.last = Some(timestamp);
        self.owed += elapsed * self.per_second / 1000.0;
        let steps = (self.owed.floor() as usize).min(cap);
        self.owed -= steps as f64;
        if self.owed >= 1.0 {
            // What the cap held back is dropped, not carried: the display is the limit.
            self.owed = self.owed.fract();
        }
        steps
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn twenty_a_second_at_sixty_and_at_a_hundred_and_forty_four_hertz() {
        for hz in [60.0, 144.0] {
            let mut p = Pacer::new(20.0);
            assert_eq!(p.due(0.0, 1000), 1, "Play answers at once");
            let steps: usize = (1..=(hz as usize))
                .map(|f| p.due(f as f64 * 1000.0 / hz, 1000))
                .sum();
            assert!((19..=20).contains(&steps), "{hz} Hz gave {steps}");
        }
    }

    #[test]
    fn a_long_gap_is_capped_and_the_cap_is_not_carried() {
        let mut p = Pacer::new(1000.0);
        assert_eq!(p.due(0.0, 10), 1);
        assert_eq!(p.due(10_000.0, 10_000), 250);
        assert_eq!(p.due(10_100.0, 5), 5);
        assert_eq!(p.due(10_101.0, 5), 1);
    }
}
