"""``HexapodEnv``: one JetHexa environment as a Gymnasium ``Env``.

Action: 18 float32 values in [−1, 1], one per joint in leg order (coxa, femur, tibia of each leg),
mapped to joint position targets around the neutral pose (or, with ``gait_prior.enabled``, around
the tripod gait's targets) by eq. 13: ``target = centre + a·scale``, ``scale`` from the ``action``
table [rad].

Observation: float32, proprioception only (eq. 12); 46 values by default, wider with optional
slices. ``env.layout`` names each slice's range (see docs/environment.md for units).

Reward: the paper's (eq. 14 on walk, eq. 18 on the avoid tasks) plus optional shaping terms;
``info["reward/<term>"]`` carries each weighted term and ``info["reward/<term>_raw"]`` each term
before weighting; they sum to the reward.

Episode: ``terminated`` on a fall (torso too low, tilted past ``termination.max_tilt``, torso on
the ground), a physics divergence, or with ``termination.pit_entry`` a pit entry; ``truncated``
after ``episode_seconds`` (500 steps at 50 Hz by default). On the step that ends an episode,
``info["metrics"]`` holds the evaluator's metrics of the episode (the keys of ``hexapod eval``'s
JSON ``episodes`` entries) and its undiscounted ``return``.

Seeding: ``reset(seed=s)`` starts the episode of seed ``s`` (its terrain and spawn), the one
``HexapodEnv`` in Rust starts from ``reset(s)``; ``reset()`` draws the next seed from the env's
``np_random``.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from hexapod import _native
from hexapod._config import nest, to_json

ACT_DIM = 18
"""Action width: one target per joint."""

INFO_KEYS: list[str] = _native.info_keys()
"""Keys of every step's ``info``, in the native row's order."""

FLAG_KEYS: frozenset[str] = frozenset(_native.info_flags())
"""The ``info`` entries that are ``bool``."""


def seed_from(rng: np.random.Generator) -> int:
    """The next episode seed drawn from a Gymnasium ``np_random``."""
    return int(rng.integers(0, 2**63))


def spaces_of(native: Any) -> tuple[spaces.Box, spaces.Box]:
    """(observation space, action space) of one env of a native ``Env`` or ``VecEnv``."""
    low, high = native.bounds()
    obs = spaces.Box(np.asarray(low, np.float32), np.asarray(high, np.float32), dtype=np.float32)
    return obs, spaces.Box(-1.0, 1.0, (ACT_DIM,), np.float32)


class HexapodEnv(gym.Env[np.ndarray, np.ndarray]):
    """A JetHexa in MuJoCo on the terrain of ``task`` (``walk``, ``avoid-pit``, ``avoid-slope``).

    Args:
        task: the task (``hexapod.TASKS``).
        config: env settings as a (nested) dict with the TOML ``[env]`` table's keys.
        render_mode: only ``None`` (the env has no renderer).
        **settings: more settings, nested dicts or dotted keys (``**{"reward.speed": 5.0}``);
            they override ``config``.

    Raises:
        ValueError: an unknown key or a value out of range, with the TOML parser's message.
    """

    metadata: dict[str, Any] = {"render_modes": [], "render_fps": 50}

    def __init__(
        self,
        task: str = "walk",
        *,
        config: Mapping[str, Any] | None = None,
        render_mode: str | None = None,
        **settings: Any,
    ) -> None:
        if render_mode is not None:
            raise ValueError(f"render_mode {render_mode!r}: HexapodEnv has no renderer")
        table = nest(config, settings)
        if table.setdefault("task", task) != task:
            raise ValueError(f"env config: `task` = {table['task']!r} contradicts task {task!r}")
        self._native = _native.Env(to_json(table))
        self.render_mode = None
        self.config: dict[str, Any] = json.loads(self._native.config_json())
        """The resolved env config: every key, defaults filled in."""
        self.observation_space, self.action_space = spaces_of(self._native)
        self.dt: float = self._native.dt
        """Control period [s]."""
        self.max_steps: int = self._native.max_steps
        """Episode length [control steps]."""
        self.layout: dict[str, slice] = {n: slice(a, b) for n, a, b, _ in self._native.layout()}
        """Observation slices by name (``orientation``, ``joint_pos``, ...)."""
        self.metadata = {**self.metadata, "render_fps": round(1.0 / self.dt)}
        self._info = np.empty(len(INFO_KEYS), np.float64)

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        """Start an episode: of ``seed`` if given, else of the next seed from ``np_random``."""
        super().reset(seed=seed)
        obs = np.empty(self.observation_space.shape, np.float32)
        self._native.reset(seed if seed is not None else seed_from(self.np_random), obs)
        return obs, {}

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        """Apply ``action`` for one control period (``self.dt``)."""
        a = np.ascontiguousarray(action, dtype=np.float32)
        obs = np.empty(self.observation_space.shape, np.float32)
        reward, terminated, truncated, metrics = self._native.step(a, obs, self._info)
        info: dict[str, Any] = dict(zip(INFO_KEYS, self._info.tolist()))
        for k in FLAG_KEYS:
            info[k] = bool(info[k])
        if metrics is not None:
            info["metrics"] = json.loads(metrics)
        return obs, reward, terminated, truncated, info
