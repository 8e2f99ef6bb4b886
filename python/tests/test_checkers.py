"""Gymnasium's and Stable-Baselines3's own env checkers pass, with every warning an error."""

import warnings

import gymnasium as gym
import pytest
from gymnasium.utils.env_checker import check_env as gym_check_env
from stable_baselines3.common.env_checker import check_env as sb3_check_env

import hexapod

IDS = [hexapod.env_id(t) for t in hexapod.TASKS]


@pytest.mark.parametrize("env_id", IDS)
def test_gymnasium_check_env(env_id):
    env = gym.make(env_id).unwrapped
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        gym_check_env(env)


@pytest.mark.parametrize("env_id", IDS)
def test_sb3_check_env(env_id):
    env = gym.make(env_id).unwrapped
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        sb3_check_env(env, warn=True)


def test_gym_make_with_its_passive_checker_is_silent():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        env = gym.make("hexapod/AvoidSlope-v0")
        env.reset(seed=1)
        for _ in range(3):
            env.step(env.action_space.sample())
        env.close()
