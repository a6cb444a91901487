//! A run of consecutive seeds, as the pages that train several seeds number them: the first
//! seed, then one more each time, wrapping round from `2**64 - 1` to 0. The scripts write it
//! as Python and name it in words.

/// `count` seeds from `first` on, in order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Seeds {
    /// The first seed.
    pub first: u64,
    /// How many seeds.
    pub count: u64,
}

impl Seeds {
    /// The seeds, in order.
    pub fn list(&self) -> Vec<u64> {
        (0..self.count)
            .map(|k| self.first.wrapping_add(k))
            .collect()
    }

    /// The seeds as a Python expression: `range(0, 20)`, or the list itself when they wrap
    /// round past `2**64 - 1` to 0.
    pub fn expression(&self) -> String {
        let first = self.first;
        match first.checked_add(self.count) {
            Some(end) => format!("range({first}, {end})"),
            None if first.checked_add(self.count.saturating_sub(1)).is_some() => {
                format!("range({first}, 2**64)")
            }
            None => {
                let seeds: Vec<String> = self.list().iter().map(u64::to_string).collect();
                format!("[{}]", seeds.join(", "))
            }
        }
    }

    /// The seeds in words: `7`, or `0 to 19`.
    pub fn text(&self) -> String {
        let list = self.list();
        match (list.first(), list.last()) {
            (Some(a), Some(b)) if a != b => format!("{a} to {b}"),
            (Some(a), _) => a.to_string(),
            _ => String::new(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seeds_read_as_a_range_unless_they_wrap() {
        let s = Seeds {
            first: 0,
            count: 20,
        };
        assert_eq!(
            (s.expression(), s.text()),
            ("range(0, 20)".into(), "0 to 19".into())
        );
        let last = Seeds {
            first: u64::MAX,
            count: 1,
        };
        assert_eq!(last.expression(), "range(18446744073709551615, 2**64)");
        assert_eq!(last.text(), "18446744073709551615");
        let wraps = Seeds {
            first: u64::MAX,
            count: 2,
        };
        assert_eq!(wraps.expression(), "[18446744073709551615, 0]");
        assert_eq!(wraps.list(), vec![u64::MAX, 0]);
    }
}
