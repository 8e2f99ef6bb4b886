"""Summary of bench/compare.sh's lines ({"round", "run", "result": {"threads", "grad_steps_per_s"}}):
per thread count, the median and min-max of each implementation's rate and of the Rust/JAX and
Rust/PyTorch ratios formed within each round. Prints one JSON object."""
import json, statistics, sys
from collections import defaultdict


def spread(v):
    return {"median": statistics.median(v), "min": min(v), "max": max(v), "n": len(v)}


rates = defaultdict(dict)  # (threads, round) -> run -> rate
names = {}
for line in sys.stdin:
    line = line.strip()
    if not line:
        continue
    d = json.loads(line)
    res = d["result"]
    rates[(res["threads"], d["round"])][d["run"]] = res["grad_steps_per_s"]
    names[d["run"]] = res.get("impl", d["run"])
out = {"implementations": names, "threads": {}}
for t in sorted({t for t, _ in rates}):
    rounds = [r for (tt, _), r in rates.items() if tt == t]
    row = {run: spread([r[run] for r in rounds if run in r]) for run in ("rust", "jax", "torch")
           if any(run in r for r in rounds)}
    for other in ("jax", "torch"):
        paired = [r["rust"] / r[other] for r in rounds if "rust" in r and other in r]
        if paired:
            row[f"rust_over_{other}"] = spread(paired)
    out["threads"][str(t)] = row
print(json.dumps(out, indent=1))
