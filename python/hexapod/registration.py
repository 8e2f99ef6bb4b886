"""Gymnasium ids for the Rust env's tasks: ``walk`` → ``hexapod/Walk-v0``, ``avoid-pit`` →
``hexapod/AvoidPit-v0``. The list comes from the Rust side, so a task added there (``mixed``)
gets its id without a change here."""

from __future__ import annotations

import gymnasium as gym

from hexapod import _native

TASKS: tuple[str, ...] = tuple(_native.tasks())
"""The tasks the Rust env knows, by their TOML / CLI names."""


def env_id(task: str) -> str:
    """The Gymnasium id of ``task``."""
    return "hexapod/" + "".join(part.capitalize() for part in task.split("-")) + "-v0"


def register_envs() -> list[str]:
    """Register every task (idempotent); returns the ids."""
    ids = []
    for task in TASKS:
        i = env_id(task)
        if i not in gym.registry:
            # No TimeLimit wrapper: the env truncates at `episode_seconds` itself.
            gym.register(
                id=i,
                entry_point="hexapod.env:HexapodEnv",
                vector_entry_point="hexapod.vector:HexapodVectorEnv",
                kwargs={"task": task},
            )
        ids.append(i)
    return ids
