//! A count with its noun, in the singular for one: "1 seed", "10 seeds". A learner may ask for
//! one seed, and "train 1 seeds" reads as a slip.

/// `n` and `noun`, with an "s" unless `n` is 1 (every noun it is given takes one).
pub fn counted(n: u64, noun: &str) -> String {
    let s = if n == 1 { "" } else { "s" };
    format!("{n} {noun}{s}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_is_singular_and_every_other_count_plural() {
        assert_eq!(counted(1, "seed"), "1 seed");
        assert_eq!(counted(0, "seed"), "0 seeds");
        assert_eq!(counted(10, "run"), "10 runs");
    }
}
