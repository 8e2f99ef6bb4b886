"""SGEMM floor for `hexapod bench learner`: times given products with numpy's BLAS.

Reads JSON from stdin: {"threads": T, "seconds": S, "clock": "wall"|"thread-cpu",
"shapes": [{"kind": "Nt"|"Nn"|"Tn", "m", "n", "k"}]} and prints one JSON line: the BLAS library
(threadpoolctl), seconds per pass over all shapes (median over ~50 ms windows, best of the
repeats), and the 256^3 rate in GFLOP/s. "thread-cpu" (one thread only) counts this thread's
CPU time, so that time sliced away to other processes on a shared machine does not count.
Shapes follow crates/nn/src/gemm: Nt C = A B^T (A [m,k], B [n,k]); Nn C = A B (B [k,n]);
Tn C = A^T B (A [k,m], B [k,n]). Results go into preallocated outputs (`out=`), as the
Rust engine writes into its buffers.
"""
import json, os, sys, time

import numpy as np
import threadpoolctl


def operands(kind, m, n, k):
    a = np.full((k, m) if kind == "Tn" else (m, k), 0.01, np.float32)
    b = np.full((n, k) if kind == "Nt" else (k, n), 0.01, np.float32)
    a = a.T if kind == "Tn" else a
    b = b.T if kind == "Nt" else b
    return a, b, np.zeros((m, n), np.float32)


def seconds_per_pass(jobs, seconds, clock):
    def run():
        for a, b, c in jobs:
            np.matmul(a, b, out=c)

    run()
    windows, t0 = [], clock()
    while clock() - t0 < seconds or len(windows) < 3:
        tw, n = clock(), 0
        while clock() - tw < 0.05 or n < 2:
            run()
            n += 1
        windows.append((clock() - tw) / n)
    windows.sort()
    return windows[len(windows) // 2]


def main():
    req = json.load(sys.stdin)
    threads = int(req["threads"])
    os.sched_setaffinity(0, set(range(min(threads, os.cpu_count() or 1))))
    with threadpoolctl.threadpool_limits(limits=threads, user_api="blas"):
        info = [i for i in threadpoolctl.threadpool_info() if i["user_api"] == "blas"]
        jobs = [operands(s["kind"], s["m"], s["n"], s["k"]) for s in req["shapes"]]
        cube = [operands("Nt", 256, 256, 256)]
        secs = float(req["seconds"])
        clock = time.thread_time if req.get("clock") == "thread-cpu" and threads == 1 else time.perf_counter
        update = min(seconds_per_pass(jobs, secs / 2, clock) for _ in range(2))
        cube_s = min(seconds_per_pass(cube, 0.1, clock) for _ in range(3))
    lib = info[0] if info else {}
    print(json.dumps({
        "library": f"{lib.get('internal_api', 'unknown')} {lib.get('version', '')} "
                   f"({lib.get('architecture', '?')} kernels, numpy {np.__version__})",
        "threads": threads,
        "clock": "thread-cpu" if clock is time.thread_time else "wall",
        "pass_s": update,
        "sgemm_256_gflops": 2 * 256**3 / cube_s / 1e9,
    }))


if __name__ == "__main__":
    main()
