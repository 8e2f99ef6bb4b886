"""A policy with memory (the blind actor's window of past observations) from Python: ``reset``
restarts the window, and stepping it in the Gymnasium env gives the episode ``hexapod eval``
runs. The policy is trained here from configs/blind.toml for a few hundred steps: its weights
are barely trained, its shapes are the real blind actor's."""

import json
import subprocess

import numpy as np
import pytest

import hexapod
from test_policy import read_trace, run_eval_episode

STEPS = 40


@pytest.fixture(scope="module")
def history_run(root, hexapod_bin, tmp_path_factory):
    out = tmp_path_factory.mktemp("blind") / "run"
    sets = ["total_steps=300", "sac.replay.learning_starts=200", "sac.replay.buffer_size=1000",
            "env.episode_seconds=2"]
    cmd = [hexapod_bin, "train", "--config", root / "configs" / "blind.toml", "--out", out]
    for s in sets:
        cmd += ["--set", s]
    subprocess.run(cmd, check=True, capture_output=True)
    return out


def eval_env(policy, task):
    """The env `hexapod eval` steps: the policy's config with the evaluation protocol (every
    episode has its obstacle, a pit entry does not end it, no curriculum draw)."""
    return policy.make_env(task, **hexapod.EVAL_SETTINGS)


def observations(policy, env, seed):
    """Observations of (up to) the first STEPS steps of the policy's own episode, with its
    actions."""
    obs, _ = env.reset(seed=seed)
    policy.reset()
    seen, actions = [], []
    for _ in range(STEPS):
        seen.append(obs)
        actions.append(policy.act(obs))
        obs, _, terminated, truncated, _ = env.step(actions[-1])
        if terminated or truncated:
            break
    return seen, np.stack(actions)


def test_reset_restarts_the_window(history_run):
    policy = hexapod.Policy.load(history_run)
    assert policy.memory
    seen, first = observations(policy, policy.make_env(), seed=5)
    policy.reset()
    again = np.stack([policy.act(o) for o in seen])
    assert np.array_equal(first, again), "the same observations after a reset must give the same actions"
    # Without a reset the window still holds the first pass: the actions must differ.
    carried = np.stack([policy.act(o) for o in seen])
    assert np.max(np.abs(carried - first)) > 1e-6, "the window does not reach the action"
    policy.reset()
    assert np.array_equal(first[0], policy.act(seen[0]))


def test_each_row_of_a_batch_keeps_its_own_window(history_run):
    policy = hexapod.Policy.load(history_run)
    seen, first = observations(policy, policy.make_env(), seed=6)
    policy.reset()
    # Robot 0 sees the episode, robot 1 a constant observation: robot 0 acts as alone.
    batch = np.stack([policy.act(np.stack([o, seen[0]])) for o in seen])
    assert np.array_equal(batch[:, 0], first)


def test_the_gymnasium_episode_is_the_one_hexapod_eval_runs(history_run, hexapod_bin, tmp_path):
    seed, task = 77, "avoid-pit"
    subprocess.run(
        [hexapod_bin, "eval", "--policy", history_run, "--task", task, "--episodes", "1",
         "--seed", str(seed), "--json", tmp_path / "eval.json", "--trace", tmp_path / "trace.csv"],
        check=True, capture_output=True,
    )
    expected = json.loads((tmp_path / "eval.json").read_text())["episodes"][0]
    policy = hexapod.Policy.load(history_run)
    env = eval_env(policy, task)
    # A first episode leaves the window full: the reset must clear it for the evaluated one.
    observations(policy, env, seed=1)
    metrics, positions = run_eval_episode(policy, env, hexapod.eval_episode_seed(seed, 0))
    assert metrics == expected
    rows = read_trace(tmp_path / "trace.csv")
    assert len(rows) == len(positions)
    for row, (t, x, y, z) in zip(rows, positions):
        assert float(row["t_s"]) == pytest.approx(t, abs=1e-9)
        assert [float(row[c]) for c in ("x_m", "y_m", "z_m")] == pytest.approx([x, y, z], abs=1e-6)
