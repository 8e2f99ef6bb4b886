"""RLlib (Ray) trains PPO on the registered env with two env runners, each its own process:
the script that docs/python.md scales out to a Ray cluster."""

import pytest

ray = pytest.importorskip("ray")  # pinned in python/requirements-test.txt, so always present there

from ray.rllib.algorithms.ppo import PPOConfig  # noqa: E402


@pytest.mark.slow
def test_ppo_two_iterations_with_two_env_runners():
    ray.init(num_cpus=3, object_store_memory=200 * 1024**2, include_dashboard=False, log_to_driver=False)
    try:
        config = (
            PPOConfig()
            # "module:id": every env runner process imports `hexapod`, which registers the ids.
            .environment("hexapod:hexapod/Walk-v0", env_config={"v_target": 0.4})
            .env_runners(num_env_runners=2, num_envs_per_env_runner=1, rollout_fragment_length=100)
            .training(train_batch_size_per_learner=200, minibatch_size=100, num_epochs=2)
            .debugging(seed=0)
        )
        algo = config.build_algo()
        results = [algo.train() for _ in range(2)]
        algo.stop()
    finally:
        ray.shutdown()
    sampled = results[-1]["env_runners"]["num_env_steps_sampled_lifetime"]
    assert sampled >= 400
    assert results[-1]["training_iteration"] == 2
