"""Episodes through the Gymnasium env: seeding, the reward's terms, terminated vs truncated,
the evaluator's metrics."""

import numpy as np
import pytest

import hexapod

SHORT = {"episode_seconds": 0.2}  # 10 control steps at 50 Hz


def rollout(env, seed, actions):
    obs, _ = env.reset(seed=seed)
    out = [obs]
    for a in actions:
        obs, reward, terminated, truncated, info = env.step(a)
        out.append((obs, reward, terminated, truncated, info))
        if terminated or truncated:
            break
    return out


def same(a, b):
    assert np.array_equal(a[0], b[0])
    for x, y in zip(a[1:], b[1:]):
        assert np.array_equal(x[0], y[0]) and x[1:] == y[1:]


def test_reset_with_a_seed_replays_the_episode():
    env = hexapod.HexapodEnv("avoid-pit")
    actions = np.random.default_rng(0).uniform(-1, 1, (30, 18)).astype(np.float32)
    first = rollout(env, 7, actions)
    hexapod.HexapodEnv("walk").reset(seed=3)  # another env in between changes nothing
    same(first, rollout(env, 7, actions))
    same(first, rollout(hexapod.HexapodEnv("avoid-pit"), 7, actions))


def test_another_seed_is_another_terrain():
    # The spawn area is level on every terrain, so the robot walks (the gait prior, zero
    # residual) until the ground under it differs.
    env = hexapod.HexapodEnv("walk", **{"gait_prior.enabled": True})
    heights = [[s[4]["ground_z"] for s in rollout(env, seed, np.zeros((150, 18), np.float32))[1:]] for seed in (7, 8)]
    assert heights[0] != heights[1]


def test_seedless_resets_follow_the_first_seed():
    a, b = hexapod.HexapodEnv("avoid-slope"), hexapod.HexapodEnv("avoid-slope")
    a.reset(seed=11)
    b.reset(seed=11)
    for _ in range(3):
        assert np.array_equal(a.reset()[0], b.reset()[0])


def test_the_reward_is_the_sum_of_its_weighted_terms():
    env = hexapod.HexapodEnv("avoid-pit", **{"reward.action_rate": 0.1, "reward.height_rate": 5.0})
    env.reset(seed=2)
    weighted = [k for k in hexapod.env.INFO_KEYS if k.startswith("reward/") and not k.endswith("_raw")]
    weighted.remove("reward/total")
    assert {"reward/speed", "reward/heading", "reward/obstacle", "reward/speed_raw"} <= set(hexapod.env.INFO_KEYS)
    for a in np.random.default_rng(1).uniform(-0.3, 0.3, (20, 18)).astype(np.float32):
        _, reward, _, _, info = env.step(a)
        assert reward == pytest.approx(sum(info[k] for k in weighted), abs=1e-9)
        assert reward == info["reward/total"]
        assert info["reward/action_rate"] == pytest.approx(-0.1 * info["reward/action_rate_raw"])


def test_the_time_limit_truncates_and_a_fall_terminates():
    env = hexapod.HexapodEnv("walk", **SHORT)
    steps = rollout(env, 1, np.zeros((50, 18), np.float32))[1:]
    assert len(steps) == env.max_steps == 10
    assert [s[3] for s in steps] == [False] * 9 + [True]
    assert not any(s[2] for s in steps)
    # A torso "fallen" below 0.2 m from the first step on.
    fallen = hexapod.HexapodEnv("walk", **{"termination.min_height": 0.2})
    (_, _, terminated, truncated, info), = rollout(fallen, 1, np.zeros((5, 18), np.float32))[1:]
    assert terminated and not truncated and info["fell"] is True


def test_the_last_step_carries_the_evaluators_metrics():
    env = hexapod.HexapodEnv("avoid-pit", **SHORT)
    steps = rollout(env, 4, np.zeros((50, 18), np.float32))[1:]
    assert all("metrics" not in s[4] for s in steps[:-1])
    m = steps[-1][4]["metrics"]
    assert m["steps"] == 10 and m["falls"] == 0
    assert {"distance_m", "mean_speed_mps", "vertical_std_mm", "pit_entries"} <= set(m)
    assert m["return"] == pytest.approx(sum(s[1] for s in steps))


def test_bad_actions_raise_the_rust_message():
    env = hexapod.HexapodEnv("walk")
    env.reset(seed=0)
    with pytest.raises(ValueError, match="action has 17 values, expected 18"):
        env.step(np.zeros(17, np.float32))
    bad = np.zeros(18, np.float32)
    bad[4] = np.nan
    with pytest.raises(ValueError, match=r"action\[4\] = NaN is not finite"):
        env.step(bad)
