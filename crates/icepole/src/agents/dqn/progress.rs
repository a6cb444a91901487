//! The lesson's progress lines, printed as its Python prints them.

use core::fmt;

/// A progress line of the lesson: the trailing mean after episode `episode` (every 100th).
///
/// It displays as the lesson prints it:
/// `[Episode 100] - Mean survival time over last 100 episodes was 22.06 ticks.`
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    /// The episode index (0, 100, 200, ...).
    pub episode: usize,
    /// The mean length of the last (up to) 100 episodes.
    pub mean: f64,
}

impl fmt::Display for Progress {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "[Episode {}] - Mean survival time over last 100 episodes was {} ticks.",
            self.episode,
            PythonFloat(self.mean)
        )
    }
}

/// A float that displays as Python's `str` prints it: the shortest text that reads back
/// exactly, with `.0` for whole numbers (`33.0`, `22.06`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PythonFloat(pub f64);

impl fmt::Display for PythonFloat {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        // Rust prints a whole finite float without a point ("33"); Python adds ".0".
        if x.is_finite() && x == libm::trunc(x) {
            write!(f, "{x}.0")
        } else {
            write!(f, "{x}")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::string::ToString;

    #[test]
    fn floats_print_as_python_does() {
        let python_float = |x: f64| PythonFloat(x).to_string();
        assert_eq!(python_float(33.0), "33.0");
        assert_eq!(python_float(22.06), "22.06");
        assert_eq!(python_float(100.47), "100.47");
        assert_eq!(python_float(0.1 + 0.2), "0.30000000000000004");
    }

    #[test]
    fn a_progress_line_reads_as_the_lessons() {
        let line = Progress {
            episode: 100,
            mean: 22.0,
        };
        assert_eq!(
            line.to_string(),
            "[Episode 100] - Mean survival time over last 100 episodes was 22.0 ticks."
        );
    }
}
