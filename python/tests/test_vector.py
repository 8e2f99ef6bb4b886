"""The native vector env: Gymnasium 1.x same-step autoreset, seeded like the Rust vector env,
the same episodes as single envs, whatever the thread count."""

import gymnasium as gym
import numpy as np
import pytest

import hexapod

SHORT = {"episode_seconds": 0.1}  # 5 control steps


def run(envs, seed, steps):
    obs, _ = envs.reset(seed=seed)
    out = [obs]
    rng = np.random.default_rng(5)
    for _ in range(steps):
        a = rng.uniform(-0.5, 0.5, (envs.num_envs, 18)).astype(np.float32)
        out.append(envs.step(a))
    return out


def test_same_results_for_any_thread_count():
    one = run(hexapod.HexapodVectorEnv(3, "avoid-pit", threads=1, **SHORT), 9, 12)
    two = run(hexapod.HexapodVectorEnv(3, "avoid-pit", threads=2, **SHORT), 9, 12)
    assert np.array_equal(one[0], two[0])
    for x, y in zip(one[1:], two[1:]):
        for a, b in zip(x[:4], y[:4]):
            assert np.array_equal(a, b)
        assert np.array_equal(x[4]["reward/speed"], y[4]["reward/speed"])


def test_env_i_runs_the_single_env_episodes_of_its_seeds():
    envs = hexapod.HexapodVectorEnv(2, "walk", **SHORT)
    single = hexapod.HexapodEnv("walk", **SHORT)
    obs, _ = envs.reset(seed=21)
    for i in range(2):
        first, _ = single.reset(seed=hexapod.vec_episode_seed(21, i, 0))
        assert np.array_equal(obs[i], first)
    a = np.full((2, 18), 0.2, np.float32)
    for _ in range(4):
        envs.step(a)
    obs, reward, terminated, truncated, info = envs.step(a)  # step 5: the time limit
    assert truncated.all() and not terminated.any() and truncated.dtype == np.bool_
    assert info["_final_obs"].all() and info["final_obs"][1].shape == (single.observation_space.shape[0],)
    # Same step: obs is the next episode's first observation; final_obs the last one.
    for i in range(2):
        single.reset(seed=hexapod.vec_episode_seed(21, i, 0))
        for _ in range(5):
            last, r, _, tr, step_info = single.step(a[i])
        assert tr and np.array_equal(info["final_obs"][i], last) and reward[i] == r
        assert info["final_info"]["reward/total"][i] == step_info["reward/total"]
        nxt, _ = single.reset(seed=hexapod.vec_episode_seed(21, i, 1))
        assert np.array_equal(obs[i], nxt)


def test_info_has_every_key_with_its_mask_and_the_spaces_are_batched():
    envs = gym.make_vec("hexapod/Walk-v0", num_envs=2, vectorization_mode="vector_entry_point")
    assert envs.observation_space.shape == (2, 46) and envs.action_space.shape == (2, 18)
    envs.reset(seed=0)
    obs, reward, _, _, info = envs.step(envs.action_space.sample())
    assert obs.dtype == np.float32 and obs in envs.observation_space
    for k in hexapod.env.INFO_KEYS:
        assert info[k].shape == (2,) and info[f"_{k}"].all()
    assert info["fell"].dtype == np.bool_
    assert np.array_equal(reward, info["reward/total"])
    assert "final_obs" not in info


def test_bad_input_is_refused():
    envs = hexapod.HexapodVectorEnv(2, "walk")
    envs.reset(seed=0)
    with pytest.raises(ValueError, match="got 18 action values for 2 environments"):
        envs.step(np.zeros(18, np.float32))
    with pytest.raises(ValueError, match="one base seed"):
        envs.reset(seed=[1, 2])
