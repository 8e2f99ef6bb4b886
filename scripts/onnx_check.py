"""Runs an exported ONNX actor with onnxruntime on the reference data `hexapod export
--reference DIR` wrote, and compares with the actions of the Rust forward pass.

Usage: onnx_check.py MODEL.onnx DIR [--tol 1e-5]. Prints one JSON line; exits 1 when the
largest |difference| exceeds the tolerance or a shape is wrong.
"""
import argparse
import json
import sys

import numpy as np
import onnxruntime as ort


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("model")
    ap.add_argument("ref")
    ap.add_argument("--tol", type=float, default=1e-5)
    a = ap.parse_args()
    meta = json.load(open(f"{a.ref}/reference.json"))
    d, n_act = meta["obs_dim"], meta["act_dim"]
    sess = ort.InferenceSession(a.model, providers=["CPUExecutionProvider"])
    names = ([i.name for i in sess.get_inputs()], [o.name for o in sess.get_outputs()])
    if names != (["obs"], ["action"]):
        print(json.dumps({"model": a.model, "error": f"inputs/outputs {names}"}))
        return 1
    out = {"model": a.model, "onnxruntime": ort.__version__, "tol": a.tol}
    ok = True
    for part in ["random", "episode"]:
        obs = np.fromfile(f"{a.ref}/{part}_obs.f32", dtype="<f4").reshape(-1, d)
        want = np.fromfile(f"{a.ref}/{part}_act.f32", dtype="<f4").reshape(-1, n_act)
        got = sess.run(["action"], {"obs": obs})[0]
        diff = float(np.max(np.abs(got - want)))
        out[part] = {"rows": int(obs.shape[0]), "max_abs_diff": diff}
        ok = ok and got.shape == want.shape and diff <= a.tol
    out["ok"] = ok
    print(json.dumps(out))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
