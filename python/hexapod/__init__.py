"""Gymnasium environments of a blind JetHexa hexapod in MuJoCo, stepped in Rust.

``import hexapod`` registers ``hexapod/<Task>-v0`` for every task the Rust env knows
(``hexapod/Walk-v0``, ``hexapod/AvoidPit-v0``, ``hexapod/AvoidSlope-v0``, ...), each with the
native vector env as its ``vector_entry_point``::

    import gymnasium as gym
    import hexapod

    env = gym.make("hexapod/Walk-v0", v_target=0.3, **{"reward.heading": 1.0})
    envs = gym.make_vec("hexapod/Walk-v0", num_envs=8, vectorization_mode="vector_entry_point")
    policy = hexapod.Policy.load("policies/walk")

See docs/python.md.
"""

from __future__ import annotations

import re
from importlib.util import find_spec


def _missing_mujoco(error: ImportError) -> ImportError:
    """The import error for a missing MuJoCo library, with the command that fetches it."""
    where = "third_party/mujoco/lib of the checkout the package was built from"
    spec = find_spec("hexapod._native")
    if spec is not None and spec.origin:
        # The extension records the library's directory (its rpath) in its dynamic strings.
        with open(spec.origin, "rb") as f:
            # An absolute entry starts right after a separator; `$ORIGIN/..` ones are relative.
            found = re.search(rb"(?<=[\x00:])(/[^\x00:]*third_party/mujoco/lib)", f.read())
        if found:
            where = f"`{found.group(1).decode()}`"
    return ImportError(
        f"The MuJoCo 3.17.0 library is missing from {where} ({error}).\n"
        "Fetch it (pinned, checksummed, into the repository) with:\n\n    scripts/fetch-mujoco.sh\n"
    )


try:
    from hexapod import _native
except ImportError as e:
    if "libmujoco" in str(e):
        raise _missing_mujoco(e) from e
    raise

from hexapod.env import HexapodEnv  # noqa: E402
from hexapod.policy import EVAL_SETTINGS, Policy  # noqa: E402
from hexapod.registration import TASKS, env_id, register_envs  # noqa: E402
from hexapod.vector import HexapodVectorEnv  # noqa: E402

eval_episode_seed = _native.eval_episode_seed
"""``eval_episode_seed(seed, k)``: the seed of episode k of ``hexapod eval --seed SEED``."""
vec_episode_seed = _native.vec_episode_seed
"""``vec_episode_seed(base, i, k)``: the seed of env i's k-th episode in a vector env."""

register_envs()

__all__ = [
    "EVAL_SETTINGS",
    "TASKS",
    "HexapodEnv",
    "HexapodVectorEnv",
    "Policy",
    "env_id",
    "eval_episode_seed",
    "register_envs",
    "vec_episode_seed",
]
