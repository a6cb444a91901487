//! What can go wrong in the neural-network library.

use alloc::string::String;
use core::fmt;

/// An error from building a graph, loading weights or training.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum NnError {
    /// A matrix was given data whose length is not `rows * cols`.
    DataLength {
        /// The rows asked for.
        rows: usize,
        /// The columns asked for.
        cols: usize,
        /// The length of the data given.
        len: usize,
    },
    /// An operation got operands whose shapes do not fit together.
    ShapeMismatch {
        /// The operation, such as `"matmul"`.
        op: &'static str,
        /// The left (or only) operand's shape.
        left: (usize, usize),
        /// The right operand's shape (or the shape expected).
        right: (usize, usize),
    },
    /// A gather index is not a column of the matrix it picks from.
    IndexOutOfRange {
        /// The row whose index is bad.
        row: usize,
        /// The index given.
        index: usize,
        /// The number of columns.
        cols: usize,
    },
    /// A [`Var`](super::Var) that is not on the tape (from another tape, or from before a
    /// [`Tape::clear`](super::Tape::clear)).
    UnknownVar {
        /// The variable's index.
        index: usize,
        /// The number of nodes on the tape.
        len: usize,
    },
    /// A network needs at least an input and an output size, each at least 1.
    BadLayerSizes,
    /// A hyperparameter is outside its valid range.
    InvalidHyperparameter {
        /// The parameter's name.
        name: &'static str,
        /// Why it is invalid.
        reason: &'static str,
    },
    /// Weights JSON that does not parse, or does not describe the network it is loaded into.
    BadWeights(String),
    /// A loss or gradient became NaN or infinite: training diverged.
    NonFinite {
        /// What was not finite, such as `"loss"` or `"gradient"`.
        what: &'static str,
    },
}

impl fmt::Display for NnError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            NnError::DataLength { rows, cols, len } => {
                write!(
                    f,
                    "a {rows}x{cols} matrix needs {} numbers, got {len}",
                    rows * cols
                )
            }
            NnError::ShapeMismatch { op, left, right } => write!(
                f,
                "{op}: shapes {}x{} and {}x{} do not fit",
                left.0, left.1, right.0, right.1
            ),
            NnError::IndexOutOfRange { row, index, cols } => {
                write!(f, "gather: row {row} asks for column {index} of {cols}")
            }
            NnError::UnknownVar { index, len } => {
                write!(f, "variable {index} is not on this tape of {len} nodes")
            }
            NnError::BadLayerSizes => {
                write!(
                    f,
                    "a network needs at least two layer sizes, each at least 1"
                )
            }
            NnError::InvalidHyperparameter { name, reason } => {
                write!(f, "invalid {name}: {reason}")
            }
            NnError::BadWeights(reason) => write!(f, "bad weights: {reason}"),
            NnError::NonFinite { what } => {
                write!(f, "the {what} is NaN or infinite: training diverged")
            }
        }
    }
}

impl core::error::Error for NnError {}
