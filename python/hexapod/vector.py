"""``HexapodVectorEnv``: N environments stepped in Rust, as a Gymnasium ``VectorEnv``.

One ``step`` call hands all N actions to the Rust vector env, which steps the envs on its own
worker threads with the GIL released; no Python runs per env. Ended episodes are reset inside the
same step (Gymnasium's ``AutoresetMode.SAME_STEP``, declared in ``metadata["autoreset_mode"]``):
the returned observation is the new episode's first, ``info["final_obs"]`` holds the ended
episode's last (``None`` for the others, mask ``info["_final_obs"]``) and ``info["final_info"]``
the ended envs' step info.

``info`` has one array per key of ``HexapodEnv``'s step info (every reward term and measurement,
of the step itself, before any reset), each with its ``_key`` mask. Per-episode evaluator
metrics are only in the single env; here ``gymnasium.wrappers.vector.RecordEpisodeStatistics``
gives returns and lengths.

Seeding: ``reset(seed=s)`` seeds env i's k-th episode with ``hexapod.vec_episode_seed(s, i, k)``,
the same for any thread count.
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping
from itertools import repeat
from typing import Any

import numpy as np
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from hexapod import _native
from hexapod._config import nest, to_json
from hexapod.env import ACT_DIM, FLAG_KEYS, INFO_KEYS, seed_from, spaces_of

_MASK_KEYS = [f"_{k}" for k in INFO_KEYS]
_FLAG_COLUMNS = [(k, INFO_KEYS.index(k)) for k in sorted(FLAG_KEYS)]


class HexapodVectorEnv(VectorEnv):
    """``num_envs`` JetHexa envs of one config, stepped on ``threads`` Rust threads.

    Args:
        num_envs: number of envs.
        task: the task, as for ``HexapodEnv``.
        threads: stepping threads (default: one per core, at most ``num_envs``).
        config, **settings: env settings, as for ``HexapodEnv``.
    """

    metadata: dict[str, Any] = {"autoreset_mode": AutoresetMode.SAME_STEP, "render_modes": []}

    def __init__(
        self,
        num_envs: int = 1,
        task: str = "walk",
        *,
        threads: int | None = None,
        config: Mapping[str, Any] | None = None,
        **settings: Any,
    ) -> None:
        table = nest(config, settings)
        if table.setdefault("task", task) != task:
            raise ValueError(f"env config: `task` = {table['task']!r} contradicts task {task!r}")
        threads = threads if threads is not None else min(num_envs, os.cpu_count() or 1)
        self._native = _native.VecEnv(to_json(table), num_envs, threads)
        self.num_envs = self._native.num_envs
        self.config: dict[str, Any] = json.loads(self._native.config_json())
        self.single_observation_space, self.single_action_space = spaces_of(self._native)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.dt: float = self._native.dt
        self.max_steps: int = self._native.max_steps
        self.metadata = {**self.metadata, "render_fps": round(1.0 / self.dt)}
        self.render_mode = None
        self._obs_shape = (self.num_envs, self.single_observation_space.shape[0])

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        """Reset every env from one base seed (or the next one from ``np_random``)."""
        if seed is not None and not isinstance(seed, (int, np.integer)):
            raise ValueError("HexapodVectorEnv.reset takes one base seed (an int), not one per env")
        super().reset(seed=seed)
        obs = np.empty(self._obs_shape, np.float32)
        self._native.reset(int(seed) if seed is not None else seed_from(self.np_random), obs)
        return obs, {}

    def step(
        self, actions: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        """Step every env with its row of ``actions`` (num_envs × 18)."""
        a = np.ascontiguousarray(actions, dtype=np.float32)
        if a.size != self.num_envs * ACT_DIM:
            raise ValueError(f"got {a.size} action values for {self.num_envs} environments × 18")
        n = self.num_envs
        obs = np.empty(self._obs_shape, np.float32)
        final_obs = np.empty(self._obs_shape, np.float32)
        reward = np.empty(n, np.float64)
        terminated = np.empty(n, np.uint8)
        truncated = np.empty(n, np.uint8)
        rows = np.empty((n, len(INFO_KEYS)), np.float64)
        self._native.step(a, obs, final_obs, reward, terminated, truncated, rows)
        terminated, truncated = terminated.view(np.bool_), truncated.view(np.bool_)
        info = _step_info(rows, np.ones(n, np.bool_))
        ended = terminated | truncated
        if ended.any():
            final = np.full(n, None, dtype=object)
            for i in np.flatnonzero(ended):
                final[i] = final_obs[i]
            info["final_obs"], info["_final_obs"] = final, ended
            info["final_info"], info["_final_info"] = _step_info(rows, ended), ended
        return obs, reward, terminated, truncated, info


def _step_info(rows: np.ndarray, mask: np.ndarray) -> dict[str, Any]:
    """Gymnasium's vector info: one array per key (a column of ``rows``), each with its mask."""
    info: dict[str, Any] = dict(zip(INFO_KEYS, rows.T))
    for k, j in _FLAG_COLUMNS:
        info[k] = rows[:, j] != 0.0
    info.update(zip(_MASK_KEYS, repeat(mask)))
    return info
