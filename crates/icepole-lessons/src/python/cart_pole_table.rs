//! The CartPole lesson's table size in NumPy: the Q-table a number of bins needs, made, and
//! the DQN lesson's network's weights counted, printing the widget's sentence.

use icepole::agents::dqn::DqnConfig;

use super::script::Tag;
use crate::cart_pole::table_size::{network_parameters, table_size};

/// The values of the table-size template (`python/cart_pole_table.py`) for `bins` bins.
pub fn values(bins: u32) -> Vec<(&'static str, String)> {
    let hidden: Vec<String> = DqnConfig::lesson()
        .hidden
        .iter()
        .map(ToString::to_string)
        .collect();
    vec![
        ("BINS", bins.to_string()),
        ("HIDDEN", format!("[{}]", hidden.join(", "))),
    ]
}

/// The line the panel lights for `bins` and its values: the sentence printed, with the
/// numbers it is made of.
pub fn live(bins: u32) -> (Option<Tag>, Vec<(String, String)>) {
    let (rows, values) = table_size(bins);
    let weights = network_parameters(&DqnConfig::lesson().hidden);
    let live = vec![
        ("rows".to_string(), rows.to_string()),
        ("q_table.size".to_string(), values.to_string()),
        ("weights".to_string(), weights.to_string()),
    ];
    (Some(Tag::Summary), live)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cart_pole::table_size::describe;
    use crate::python::script::Script;
    use crate::python::templates::CART_POLE_TABLE;

    #[test]
    fn the_script_sizes_the_table_the_widget_sizes() {
        let script = Script::fill(CART_POLE_TABLE.text, &values(12)).unwrap();
        let text = script.text();
        assert!(text.contains("BINS = 12\nHIDDEN = [24, 48]"), "{text}");
        let lit = script.line_of(Tag::Summary).unwrap();
        assert!(script.lines[lit].text.starts_with("print("));
        let (_, live) = live(12);
        assert_eq!(live[0], ("rows".into(), "20736".into()));
        assert_eq!(live[1], ("q_table.size".into(), "41472".into()));
        assert!(describe(12).contains("20,736 table rows, 41,472 Q-values"));
    }
}
