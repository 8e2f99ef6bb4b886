//! `hexapod-fuzz`: mutation tests of every loader the project has (policy, checkpoint, height
//! map PNG and its sidecar, eval folder, config TOML).
//!
//! Each loader starts from a valid file; each mutant flips bits, truncates, inserts bytes or
//! zeroes a run of bytes ([`mutate`]). A mutant must give an error or the same contents as the
//! original; a panic is always a failure, and for the files that hold weights (policy,
//! checkpoint) so is a load that succeeds with changed contents. For text files a person edits
//! (config, sidecar, eval JSON) a changed value that still parses is a different valid file,
//! counted but not a failure.

pub mod fixtures;
pub mod loaders;
pub mod mutate;
pub mod run;

pub use fixtures::Fixtures;
pub use loaders::{all_loaders, Loader, Verdict};
pub use mutate::{mutate, MutationKind};
pub use run::{fuzz_loader, LoaderStats};
