//! The `hexapod` command line.
fn main() {}
