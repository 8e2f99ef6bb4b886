"""Stable-Baselines3 trains on the registered env as on any Gymnasium env."""

import gymnasium as gym
import numpy as np
import torch
from stable_baselines3 import SAC
from stable_baselines3.common.monitor import Monitor

import hexapod  # noqa: F401  (registers the ids)


def test_sac_runs_2000_steps_on_walk():
    # One intra-op thread: on a loaded 2-core machine a second OpenMP thread spins at every
    # barrier waiting for a descheduled peer, which made this test take tens of minutes.
    torch.set_num_threads(1)
    env = Monitor(gym.make("hexapod/Walk-v0"))
    model = SAC("MlpPolicy", env, learning_starts=200, batch_size=64, seed=0, device="cpu", verbose=0)
    model.learn(total_timesteps=2000)
    assert model.num_timesteps == 2000
    assert model.replay_buffer.size() == 2000
    # The time limit reached SB3 as truncation: 500-step episodes, none of them "done" by a fall
    # unless the robot fell (then shorter).
    lengths = env.get_episode_lengths()
    assert lengths and all(n <= 500 for n in lengths) and sum(lengths) <= 2000
    obs, _ = env.reset(seed=0)
    action, _ = model.predict(obs, deterministic=True)
    assert action.shape == (18,) and np.all(np.abs(action) <= 1)
    # Updates happened: the critic's loss was logged.
    assert model.logger.name_to_value or model._n_updates > 0
