"""Runs an exported ONNX actor with onnxruntime on the reference data `hexapod export
--reference DIR` wrote, and compares with the actions of the Rust forward pass.

A history policy's model has the memory pair `history` -> `history_out`: each part is then run
one step at a time, feeding `history_out` back as the next step's `history`, and starting from
zeros at every index listed under `reference.resets` (where the Rust policy reset its memory).

Usage: onnx_check.py MODEL.onnx DIR [--tol 1e-5]. Prints one JSON line; exits 1 when the
largest |difference| exceeds the tolerance or a name or shape is wrong.
"""
import argparse
import json
import sys

import numpy as np
import onnxruntime as ort


def run_stepped(sess, obs, width, resets):
    """Actions for `obs` one row at a time, the memory carried from step to step."""
    starts = set(resets)
    memory = np.zeros((1, width), np.float32)
    actions = []
    for i in range(obs.shape[0]):
        if i in starts:
            memory = np.zeros((1, width), np.float32)
        act, memory = sess.run(["action", "history_out"], {"obs": obs[i : i + 1], "history": memory})
        actions.append(act[0])
    return np.stack(actions)


def check_names(sess, d, width):
    """An error message, or None when the model's inputs and outputs are what `meta` says."""
    ins = [(i.name, i.shape[1]) for i in sess.get_inputs()]
    outs = [o.name for o in sess.get_outputs()]
    want_ins, want_outs = [("obs", d)], ["action"]
    if width > 0:
        want_ins.append(("history", width))
        want_outs.append("history_out")
    if (ins, outs) != (want_ins, want_outs):
        return f"inputs {ins} outputs {outs}, expected {want_ins} {want_outs}"
    return None


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("model")
    ap.add_argument("ref")
    ap.add_argument("--tol", type=float, default=1e-5)
    a = ap.parse_args()
    meta = json.load(open(f"{a.ref}/reference.json"))
    d, n_act = meta.get("frame_dim", meta["obs_dim"]), meta["act_dim"]
    width = meta.get("memory_width", 0)
    sess = ort.InferenceSession(a.model, providers=["CPUExecutionProvider"])
    error = check_names(sess, d, width)
    if error is not None:
        print(json.dumps({"model": a.model, "error": error}))
        return 1
    out = {"model": a.model, "onnxruntime": ort.__version__, "tol": a.tol, "memory_width": width}
    ok = True
    for part in ["random", "episode"]:
        obs = np.fromfile(f"{a.ref}/{part}_obs.f32", dtype="<f4").reshape(-1, d)
        want = np.fromfile(f"{a.ref}/{part}_act.f32", dtype="<f4").reshape(-1, n_act)
        if width > 0:
            resets = meta["reference"]["resets"][part]
            got = run_stepped(sess, obs, width, resets)
        else:
            resets = []
            got = sess.run(["action"], {"obs": obs})[0]
        ok = ok and got.shape == want.shape
        diff = float(np.max(np.abs(got - want))) if got.shape == want.shape else float("inf")
        out[part] = {"rows": int(obs.shape[0]), "resets": len(resets), "max_abs_diff": diff}
        ok = ok and diff <= a.tol
    out["ok"] = ok
    print(json.dumps(out))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
