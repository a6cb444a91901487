//! Why CartPole needs a network: cut each of its four numbers into bins and a Q-table needs a
//! row for every combination, bins to the fourth power, each to be visited often enough to be
//! learnt. The network the DQN lesson uses has a fixed number of weights whatever the
//! precision of the observation.

use icepole::agents::dqn::DqnConfig;

use crate::dqn::recipe_text::grouped;

/// CartPole's observation: four numbers.
pub const OBSERVATION_NUMBERS: u32 = 4;

/// CartPole's actions: push left, push right.
pub const ACTIONS: usize = 2;

/// Fewest and most bins per number the widget offers.
pub const BINS: core::ops::RangeInclusive<u32> = 2..=30;

/// The Q-table for `bins` bins per number: `(states, values)`.
pub fn table_size(bins: u32) -> (usize, usize) {
    // At most 30^4 rows (`BINS`), well within a 32-bit usize.
    let states = (bins as usize).pow(OBSERVATION_NUMBERS);
    (states, states * ACTIONS)
}

/// The weights and biases of a network with `hidden` layers between CartPole's four inputs
/// and two outputs.
pub fn network_parameters(hidden: &[usize]) -> usize {
    let mut widths = vec![OBSERVATION_NUMBERS as usize];
    widths.extend_from_slice(hidden);
    widths.push(ACTIONS);
    widths.windows(2).map(|w| w[0] * w[1] + w[1]).sum()
}

/// The widget's sentence for `bins`.
pub fn describe(bins: u32) -> String {
    let (states, values) = table_size(bins);
    let net = network_parameters(&DqnConfig::lesson().hidden);
    format!(
        "{bins} bins for each of the 4 numbers: {bins}^4 = {} table rows, {} Q-values, each \
         learnt only from the steps that land in its own row. The lesson's network has {} \
         weights, and nearby states share them.",
        grouped(states),
        grouped(values),
        grouped(net)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_grows_with_the_fourth_power_and_the_network_does_not() {
        assert_eq!(table_size(10), (10_000, 20_000));
        assert_eq!(table_size(30), (810_000, 1_620_000));
        // 4 -> 24 -> 48 -> 2: (4*24 + 24) + (24*48 + 48) + (48*2 + 2).
        assert_eq!(network_parameters(&[24, 48]), 120 + 1200 + 98);
        assert_eq!(DqnConfig::lesson().hidden, [24, 48]);
        assert!(describe(10).contains("10^4 = 10,000 table rows, 20,000 Q-values"));
        assert!(describe(10).contains("1,418 weights"));
    }
}
