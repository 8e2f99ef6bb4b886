"""Shipped policies from Python: deterministic actions, the env they were trained on, and the
same episodes as `hexapod eval` on the same seed."""

import csv
import json
import subprocess
import tomllib

import numpy as np
import pytest

import hexapod

POLICIES = ["walk", "avoid-pit", "avoid-slope"]


def assert_contains(config, table, path=""):
    for key, value in table.items():
        if isinstance(value, dict):
            assert_contains(config[key], value, f"{path}{key}.")
        else:
            assert config[key] == value, f"{path}{key}"


@pytest.mark.parametrize("task", POLICIES)
def test_make_env_is_the_training_env(root, task):
    policy = hexapod.Policy.load(root / "policies" / task)
    with open(root / "policies" / task / "train_config.toml", "rb") as f:
        trained = tomllib.load(f)["env"]
    env = policy.make_env()
    # Every key the run wrote has its value; keys added to the config since keep their defaults.
    assert_contains(env.config, trained)
    assert env.observation_space.shape == (policy.obs_dim,)


def test_act_is_deterministic_and_batched(root):
    policy = hexapod.Policy.load(root / "policies" / "walk")
    env = policy.make_env()
    obs, _ = env.reset(seed=3)
    a = policy.act(obs)
    assert a.shape == (18,) and a.dtype == np.float32 and np.all(np.abs(a) <= 1)
    assert np.array_equal(a, policy.act(obs))
    batch = policy.act(np.stack([obs, obs * 0.5]))
    assert batch.shape == (2, 18) and np.array_equal(batch[0], a)
    policy.reset()
    assert np.array_equal(a, policy.act(obs))
    with pytest.raises(ValueError, match="expected 1 × "):
        policy.act(obs[:-1])


def test_a_missing_policy_names_the_folder(tmp_path):
    with pytest.raises(ValueError, match="no policy in"):
        hexapod.Policy.load(tmp_path)


def run_eval_episode(policy, env, seed):
    """One episode from `seed` as `hexapod eval` runs it:
    reset, clear the policy's memory, act until the end. Returns the metrics (without the
    return, which the eval file does not hold) and every step's (t, x, y, z)."""
    obs, _ = env.reset(seed=seed)
    policy.reset()
    positions = []
    while True:
        obs, _, terminated, truncated, info = env.step(policy.act(obs))
        positions.append((info["t"], info["x"], info["y"], info["z"]))
        if terminated or truncated:
            break
    metrics = dict(info["metrics"])
    metrics.pop("return")
    return metrics, positions


def read_trace(path):
    """Rows of a `hexapod eval --trace` CSV (after its `# hexapod-trace` comment line)."""
    with open(path, newline="") as f:
        assert f.readline().startswith("# hexapod-trace")
        return list(csv.DictReader(f))


@pytest.mark.parametrize("task,episodes", [("walk", 2), ("avoid-pit", 1), ("avoid-slope", 1)])
def test_the_gymnasium_episode_is_the_one_hexapod_eval_runs(root, hexapod_bin, tmp_path, task, episodes):
    seed = 123_456
    folder = root / "policies" / task
    subprocess.run(
        [hexapod_bin, "eval", "--policy", folder, "--task", task, "--episodes", str(episodes),
         "--seed", str(seed), "--json", tmp_path / "eval.json", "--trace", tmp_path / "trace.csv"],
        check=True, capture_output=True,
    )
    expected = json.loads((tmp_path / "eval.json").read_text())["episodes"]
    policy = hexapod.Policy.load(folder)
    env = policy.make_env(task, **hexapod.EVAL_SETTINGS)
    for k in range(episodes):
        metrics, positions = run_eval_episode(policy, env, hexapod.eval_episode_seed(seed, k))
        assert metrics == expected[k]
        rows = read_trace(tmp_path / ("trace.csv" if k == 0 else f"trace_{k}.csv"))
        assert len(rows) == len(positions)
        for row, (t, x, y, z) in zip(rows, positions):
            assert float(row["t_s"]) == pytest.approx(t, abs=1e-9)
            assert [float(row[c]) for c in ("x_m", "y_m", "z_m")] == pytest.approx([x, y, z], abs=1e-6)
