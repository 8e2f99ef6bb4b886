//! Runs the mutants of one loader and counts what they gave.

use crate::loaders::{Loader, Verdict};
use crate::mutate::{mutate, KINDS};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use std::cell::Cell;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::Once;
use std::time::Instant;

/// Counts for one loader.
#[derive(Clone, Debug, Default, Serialize)]
pub struct LoaderStats {
    /// Loader name.
    pub loader: String,
    /// Mutants loaded.
    pub mutants: usize,
    /// Refused with an error.
    pub rejected: usize,
    /// Loaded with the original's contents (the mutation hit padding, whitespace or a byte
    /// that was already the new value).
    pub accepted_same: usize,
    /// Loaded with other contents.
    pub accepted_changed: usize,
    /// Panicked (always a failure).
    pub panics: usize,
    /// Whether a changed load is a failure for this loader (it holds weights).
    pub holds_weights: bool,
    /// The first panic's message, if any.
    pub first_panic: Option<String>,
    /// Wall time [s].
    pub seconds: f64,
}

impl LoaderStats {
    /// No panic, and no changed contents accepted where the file holds weights.
    pub fn passed(&self) -> bool {
        self.panics == 0 && !(self.holds_weights && self.accepted_changed > 0)
    }
}

thread_local! {
    static QUIET: Cell<bool> = const { Cell::new(false) };
}

/// A panic hook that stays silent on a thread running mutants (their panics are counted).
fn install_quiet_hook() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let default = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if !QUIET.with(Cell::get) {
                default(info);
            }
        }));
    });
}

fn message(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_default()
}

/// Loads `n` mutants of `loader`'s files (kinds in turn, positions from `seed`); each file is
/// restored after its mutant. Same seed, same mutants.
pub fn fuzz_loader(loader: &Loader, n: usize, seed: u64) -> Result<LoaderStats, String> {
    install_quiet_hook();
    let originals = loader
        .files
        .iter()
        .map(|f| crate::fixtures::read(&loader.dir.join(f)))
        .collect::<Result<Vec<_>, _>>()?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut s =
        LoaderStats { loader: loader.name.into(), holds_weights: loader.holds_weights, ..Default::default() };
    let start = Instant::now();
    for i in 0..n {
        let k = rng.gen_range(0..originals.len());
        let path = loader.dir.join(loader.files[k]);
        let bytes = mutate(&originals[k], KINDS[i % KINDS.len()], &mut rng);
        std::fs::write(&path, &bytes).map_err(|e| format!("{}: {e}", path.display()))?;
        QUIET.with(|q| q.set(true));
        let got = catch_unwind(AssertUnwindSafe(|| loader.verdict()));
        QUIET.with(|q| q.set(false));
        s.mutants += 1;
        match got {
            Ok(Verdict::Rejected(_)) => s.rejected += 1,
            Ok(Verdict::Same) => s.accepted_same += 1,
            Ok(Verdict::Changed) => s.accepted_changed += 1,
            Err(p) => {
                s.panics += 1;
                s.first_panic.get_or_insert_with(|| format!("{}: {}", loader.files[k], message(&*p)));
            }
        }
        std::fs::write(&path, &originals[k]).map_err(|e| format!("{}: {e}", path.display()))?;
    }
    s.seconds = start.elapsed().as_secs_f64();
    Ok(s)
}
