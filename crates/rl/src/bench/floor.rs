//! The machine's SGEMM floor: the same products one update executes, timed with every fast
//! SGEMM the run can reach (this engine's detected kernel, `matrixmultiply`, and numpy's BLAS
//! through `bench/sgemm_floor.py` when a Python with numpy is found), on the same threads and
//! clock. The fastest defines the floor.

use super::clock::Clock;
use super::learner::time_shapes;
use crate::RlError;
use hexapod_nn::gemm::{active_kernel, set_kernel, GemmKind, GemmShape, Kernel};
use hexapod_nn::Threads;
use serde::Serialize;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// One SGEMM implementation timed on the update's products.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FloorCandidate {
    /// Implementation (`avx2-fma`, `matrixmultiply`, `openblas 0.3.29 (Haswell kernels, …)`).
    pub name: String,
    /// Seconds for all of one update's products, back to back.
    pub pass_s: f64,
    /// SGEMM 256×256×256 rate [GFLOP/s].
    pub sgemm_256_gflops: f64,
}

/// The floor and how it was found.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Floor {
    /// The candidate with the shortest pass.
    pub best: String,
    /// Its pass time [s].
    pub pass_s: f64,
    /// Every candidate timed.
    pub candidates: Vec<FloorCandidate>,
    /// Why a BLAS candidate is missing, if it is.
    pub note: Option<String>,
}

/// The CPU as `/proc/cpuinfo` names it, with family and model (`unknown` elsewhere).
pub fn cpu_model() -> String {
    let info = std::fs::read_to_string("/proc/cpuinfo").unwrap_or_default();
    let field = |key: &str| {
        info.lines()
            .find(|l| l.split(':').next().is_some_and(|k| k.trim() == key))
            .and_then(|l| l.split_once(':'))
            .map(|(_, v)| v.trim().to_string())
    };
    let name = field("model name").or_else(|| field("CPU part").map(|p| format!("CPU part {p}")));
    match (name, field("cpu family"), field("model")) {
        (Some(n), Some(f), Some(m)) => format!("{n} (family {f}, model {m})"),
        (Some(n), _, _) => n,
        _ => "unknown".into(),
    }
}

/// Times `shapes` with every reachable SGEMM on `threads` and `clock` (about `seconds` each).
pub fn machine_floor(
    shapes: &[GemmShape],
    threads: usize,
    clock: Clock,
    seconds: f64,
) -> Result<Floor, RlError> {
    let pool = Threads::new(threads)?;
    let cube = [GemmShape { kind: GemmKind::Nt, m: 256, n: 256, k: 256 }];
    let chosen = active_kernel();
    let mut candidates = Vec::new();
    for kernel in [Kernel::detect(), Kernel::Matrixmultiply] {
        if candidates.iter().any(|c: &FloorCandidate| c.name == kernel.name()) || set_kernel(kernel).is_err()
        {
            continue;
        }
        let pass_s = time_shapes(shapes, &pool, seconds, clock);
        let cube_s = time_shapes(&cube, &pool, 0.1, clock);
        candidates.push(FloorCandidate {
            name: kernel.name().into(),
            pass_s,
            sgemm_256_gflops: cube[0].flop() / cube_s / 1e9,
        });
    }
    set_kernel(chosen).map_err(|e| RlError::Config(e.to_string()))?;
    let note = match blas_floor(shapes, threads, clock, seconds) {
        Ok(c) => {
            candidates.push(c);
            None
        }
        Err(why) => {
            Some(format!("no BLAS candidate ({why}); the floor is the fastest of this engine's kernels"))
        }
    };
    let best = candidates.iter().min_by(|a, b| a.pass_s.total_cmp(&b.pass_s)).cloned();
    let best = best.ok_or_else(|| RlError::Config("no SGEMM candidate ran".into()))?;
    Ok(Floor { best: best.name, pass_s: best.pass_s, candidates, note })
}

/// A file of the repository's `bench/` folder, from the working directory or the source tree.
fn bench_file(rel: &str) -> Option<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    [PathBuf::from(rel), root.join(rel)].into_iter().find(|p| p.exists())
}

/// The Python that has numpy: `HEXAPOD_BENCH_PYTHON`, else `.venv/bin/python` (the venv of
/// `bench/requirements.txt`).
fn bench_python() -> Result<PathBuf, String> {
    if let Some(p) = std::env::var_os("HEXAPOD_BENCH_PYTHON") {
        return Ok(PathBuf::from(p));
    }
    bench_file(".venv/bin/python")
        .ok_or_else(|| "set HEXAPOD_BENCH_PYTHON or create .venv from bench/requirements.txt".into())
}

/// numpy's BLAS on the same products, in a subprocess with `OPENBLAS_CORETYPE` and
/// `OPENBLAS_L2_SIZE` removed (they pin an older, slower kernel on some CPUs).
fn blas_floor(
    shapes: &[GemmShape],
    threads: usize,
    clock: Clock,
    seconds: f64,
) -> Result<FloorCandidate, String> {
    let py = bench_python()?;
    let script = bench_file("bench/sgemm_floor.py").ok_or("bench/sgemm_floor.py not found")?;
    let kind = |k: GemmKind| format!("{k:?}");
    let req = serde_json::json!({
        "threads": threads,
        "seconds": seconds,
        "clock": clock.name(),
        "shapes": shapes.iter().map(|s| serde_json::json!({"kind": kind(s.kind), "m": s.m, "n": s.n, "k": s.k})).collect::<Vec<_>>(),
    });
    let mut child = Command::new(&py)
        .arg(&script)
        .env_remove("OPENBLAS_CORETYPE")
        .env_remove("OPENBLAS_L2_SIZE")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("{}: {e}", py.display()))?;
    if let Some(mut stdin) = child.stdin.take() {
        stdin.write_all(req.to_string().as_bytes()).map_err(|e| e.to_string())?;
    }
    let out = child.wait_with_output().map_err(|e| e.to_string())?;
    if !out.status.success() {
        let err = String::from_utf8_lossy(&out.stderr);
        return Err(format!("{} failed: {}", script.display(), err.lines().last().unwrap_or("")));
    }
    let v: serde_json::Value =
        serde_json::from_slice(&out.stdout).map_err(|e| format!("sgemm_floor.py output: {e}"))?;
    let num = |k: &str| v[k].as_f64().ok_or(format!("sgemm_floor.py output: no `{k}`"));
    Ok(FloorCandidate {
        name: v["library"].as_str().unwrap_or("blas").into(),
        pass_s: num("pass_s")?,
        sgemm_256_gflops: num("sgemm_256_gflops")?,
    })
}
