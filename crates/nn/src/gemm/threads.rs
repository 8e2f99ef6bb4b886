//! The learner's thread budget and the split decision.

use super::products::SPLIT_MIN_FLOP;
use std::sync::Once;

static SINGLE_THREADED_MM: Once = Once::new();

/// Forces `matrixmultiply` to use a single thread (its own pool would compete with the engine's; the
/// thread count is [`Threads`]'s business). `matrixmultiply` reads `MATMUL_NUM_THREADS` once,
/// at its first product, so this runs from [`crate::Network::new`] and [`Threads::new`].
pub fn disable_matrixmultiply_threading() {
    SINGLE_THREADED_MM.call_once(|| {
        // A safe function in edition 2021; it runs once, before any product reads the variable.
        std::env::set_var("MATMUL_NUM_THREADS", "1");
    });
}

/// A thread budget for the learner: `1` runs everything on the caller, `n > 1` owns a rayon
/// pool of `n` workers in which [`Threads::install`] runs a closure.
pub struct Threads {
    pool: Option<rayon::ThreadPool>,
    n: usize,
}

impl std::fmt::Debug for Threads {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Threads({})", self.n)
    }
}

impl Threads {
    /// A budget of `n` threads (`0` is treated as `1`). Returns an error if the pool cannot start.
    pub fn new(n: usize) -> Result<Self, rayon::ThreadPoolBuildError> {
        disable_matrixmultiply_threading();
        let n = n.max(1);
        let pool = if n > 1 { Some(rayon::ThreadPoolBuilder::new().num_threads(n).build()?) } else { None };
        Ok(Self { pool, n })
    }

    /// The one-thread budget (no pool).
    pub fn single() -> Self {
        Self { pool: None, n: 1 }
    }

    /// Number of threads.
    pub fn count(&self) -> usize {
        self.n
    }

    /// Runs `f` with this budget: products inside it are split across the pool.
    pub fn install<R: Send>(&self, f: impl FnOnce() -> R + Send) -> R {
        match &self.pool {
            Some(pool) => pool.install(f),
            None => f(),
        }
    }
}

thread_local! {
    static SERIAL: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Runs `f` with product splitting switched off on the calling thread (for callers that
/// already run independent work on every thread, e.g. the two critics side by side).
pub fn serial<R>(f: impl FnOnce() -> R) -> R {
    let old = SERIAL.with(|s| s.replace(true));
    let r = f();
    SERIAL.with(|s| s.set(old));
    r
}

/// Number of blocks to cut a product of `flop` operations into.
pub(super) fn split_count(flop: usize) -> usize {
    if flop < SPLIT_MIN_FLOP || rayon::current_thread_index().is_none() || SERIAL.with(|s| s.get()) {
        1
    } else {
        rayon::current_num_threads()
    }
}
