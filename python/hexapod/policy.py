"""``Policy``: a trained or shipped policy (``policies/<task>/``) acting from Python."""

from __future__ import annotations

import json
import os
from typing import Any

import numpy as np

from hexapod import _native
from hexapod.env import HexapodEnv
from hexapod.vector import HexapodVectorEnv


class Policy:
    """A policy file (``policy.safetensors``) with the env config it was trained on.

    ``act`` is deterministic (the mean action, as ``hexapod eval`` runs it). Load with
    ``Policy.load("policies/walk")``.
    """

    def __init__(self, native: Any) -> None:
        self._native = native
        env = native.env_config_json()
        self.env_config: dict[str, Any] | None = json.loads(env) if env is not None else None
        """The env config recorded with the policy (the run's ``[env]`` table), or ``None``."""

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> Policy:
        """Load the policy in a shipped-policy or run folder (or a ``.safetensors`` file)."""
        return cls(_native.Policy(os.fspath(path)))

    @property
    def path(self) -> str:
        """The policy file."""
        return os.fspath(self._native.path)

    @property
    def algo(self) -> str:
        """Algorithm that trained it (``sac``, ``td3``, ``ppo``)."""
        return self._native.algo

    @property
    def obs_dim(self) -> int:
        """Observation width it reads: the env's observation (a policy with memory keeps its
        window of past observations inside)."""
        return self._native.obs_dim

    @property
    def act_dim(self) -> int:
        """Action width it writes."""
        return self._native.act_dim

    @property
    def memory(self) -> bool:
        """Whether the actor keeps a window of past observations (``reset`` clears it)."""
        return self._native.memory

    def act(self, obs: np.ndarray) -> np.ndarray:
        """Deterministic action(s): ``(obs_dim,)`` → ``(act_dim,)``, ``(n, obs_dim)`` →
        ``(n, act_dim)``. With memory, each call is one control step and row ``i`` is robot
        ``i`` (its own window), so keep the batch size fixed within an episode."""
        x = np.ascontiguousarray(obs, dtype=np.float32)
        n = 1 if x.ndim == 1 else x.shape[0]
        out = np.empty((n, self._native.act_dim), np.float32)
        self._native.act(x, out, n)
        return out[0] if x.ndim == 1 else out

    def reset(self) -> None:
        """Forget the episode so far: call at every env reset. An actor over a window of past
        observations restarts from an empty window (every robot of the batch), as ``hexapod
        eval`` does at each episode start; a no-op for a memoryless actor."""
        self._native.reset()

    def _settings(self, task: str | None) -> tuple[str, dict[str, Any]]:
        if self.env_config is None:
            raise ValueError(f"`{self.path}` records no env config")
        table = dict(self.env_config)
        recorded = table.pop("task")
        return (task or recorded), table

    def make_env(self, task: str | None = None, **settings: Any) -> HexapodEnv:
        """The env configured as the policy was trained (observation layout, gait prior, control
        rate, ...), on ``task`` (default: its own); ``settings`` override keys as in
        ``HexapodEnv``. ``hexapod eval`` additionally sets ``termination.pit_entry = False`` and
        ``obstacle_prob = 1``, and takes the task's own terrain and episode length
        (``EVAL_SETTINGS``)."""
        t, table = self._settings(task)
        env = HexapodEnv(t, config=table, **settings)
        self._check(env.observation_space.shape[0])
        return env

    def make_vector_env(
        self, num_envs: int, task: str | None = None, *, threads: int | None = None, **settings: Any
    ) -> HexapodVectorEnv:
        """``make_env``'s config as a native vector env of ``num_envs`` envs."""
        t, table = self._settings(task)
        env = HexapodVectorEnv(num_envs, t, threads=threads, config=table, **settings)
        self._check(env.single_observation_space.shape[0])
        return env

    def _check(self, obs_dim: int) -> None:
        if obs_dim != self.obs_dim:
            raise ValueError(
                f"the env's observation has {obs_dim} values, the policy `{self.path}` reads {self.obs_dim}"
            )


EVAL_SETTINGS: dict[str, Any] = {
    "termination.pit_entry": False,
    "obstacle_prob": 1.0,
    # The task's own terrain and episode length, whatever the training drew from.
    "terrain": None,
    "episode_seconds": None,
    **{f"curriculum.{task}": 0.0 for task in ("walk", "avoid-pit", "avoid-slope", "mixed")},
}
"""What ``hexapod eval`` changes in a policy's env config: every episode has its obstacle, an
entry into a pit does not end the episode (the evaluator counts it), and no training curriculum
draws the task (``crates/train/src/evaluate.rs``, ``eval_config``)."""
