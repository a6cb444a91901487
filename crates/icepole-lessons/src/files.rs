//! What the app writes to files and to the browser's storage, and reads back: each format
//! checks everything before it hands anything over, so a damaged or foreign file changes
//! nothing.

pub mod qtable_file;
pub mod saved_run;

/// The largest file an import reads: the core's limit for every file it loads (1 MiB, twice
/// a Q-table file of the largest lake), so anything bigger is refused before it is read.
pub const MAX_IMPORT_BYTES: usize = icepole::limits::MAX_IMPORT_BYTES;
