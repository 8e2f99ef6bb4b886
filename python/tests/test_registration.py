"""Every task the Rust env knows is a Gymnasium id."""

import gymnasium as gym
import numpy as np

import hexapod


def test_every_rust_task_is_registered():
    assert {"walk", "avoid-pit", "avoid-slope"} <= set(hexapod.TASKS)
    for task in hexapod.TASKS:
        env_id = hexapod.env_id(task)
        assert env_id in gym.registry
        env = gym.make(env_id)
        assert env.unwrapped.config["task"] == task
        env.close()
    assert hexapod.env_id("avoid-pit") == "hexapod/AvoidPit-v0"


def test_spaces_are_float32_boxes_with_the_real_bounds():
    env = gym.make("hexapod/Walk-v0", **{"obs.prev_action": True}).unwrapped
    obs_space, act_space = env.observation_space, env.action_space
    assert obs_space.dtype == np.float32 and act_space.dtype == np.float32
    assert act_space.shape == (18,) and np.all(act_space.low == -1) and np.all(act_space.high == 1)
    q = env.layout["orientation"]
    assert np.all(obs_space.low[q] == -1) and np.all(obs_space.high[q] == 1)
    a = env.layout["prev_action"]
    assert np.all(obs_space.low[a] == -1) and np.all(obs_space.high[a] == 1)
    assert np.all(np.isfinite(obs_space.low)) and np.all(np.isfinite(obs_space.high))
    assert np.all(obs_space.high[env.layout["joint_vel"]] == np.float32(100.0 * 0.1))  # 100 rad/s, scaled
    assert obs_space.shape == (46 + 18,)


def test_the_native_vector_env_is_the_vector_entry_point():
    envs = gym.make_vec("hexapod/AvoidPit-v0", num_envs=2, vectorization_mode="vector_entry_point")
    assert isinstance(envs, hexapod.HexapodVectorEnv)
    assert envs.config["task"] == "avoid-pit"
    assert envs.metadata["autoreset_mode"] == gym.vector.AutoresetMode.SAME_STEP
    envs.close()


def test_random_actions_stay_inside_the_observation_bounds():
    for task in hexapod.TASKS:
        env = hexapod.HexapodEnv(task)
        env.action_space.seed(0)
        for seed in range(3):
            obs, _ = env.reset(seed=seed)
            for _ in range(200):
                assert obs in env.observation_space
                obs, _, terminated, truncated, _ = env.step(env.action_space.sample())
                if terminated or truncated:
                    break
