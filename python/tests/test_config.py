"""Keyword arguments are the TOML config's keys; a bad key fails as it does in a TOML file."""

import subprocess

import gymnasium as gym
import pytest

import hexapod


def test_nested_and_dotted_keys_reach_the_rust_config():
    env = gym.make(
        "hexapod/Walk-v0",
        v_target=0.3,
        reward={"speed": 5.0},
        **{"reward.heading": 1.5, "obs.prev_action": True, "gait_prior.enabled": True},
    ).unwrapped
    c = env.config
    assert c["v_target"] == 0.3
    assert c["reward"]["speed"] == 5.0 and c["reward"]["heading"] == 1.5
    assert c["obs"]["prev_action"] is True and c["gait_prior"]["enabled"] is True
    assert "prev_action" in env.layout and "gait_phase" in env.layout
    assert c["reward"]["power"] == 0.0  # untouched keys keep their defaults


def test_a_config_dict_and_settings_merge_with_settings_winning():
    env = hexapod.HexapodEnv("walk", config={"reward": {"speed": 2.0, "heading": 0.1}}, **{"reward.speed": 3.0})
    assert env.config["reward"]["speed"] == 3.0 and env.config["reward"]["heading"] == 0.1


def test_an_unknown_key_gets_the_same_error_as_in_a_toml_file(tmp_path, hexapod_bin):
    with pytest.raises(ValueError) as py_err:
        gym.make("hexapod/Walk-v0", **{"reward.speeed": 1.0})
    bad = tmp_path / "bad.toml"
    bad.write_text('algo = "sac"\n[env.reward]\nspeeed = 1.0\n')
    cli = subprocess.run(
        [hexapod_bin, "train", "--config", bad, "--out", tmp_path / "run"], capture_output=True, text=True
    )
    assert cli.returncode != 0
    serde_line = next(line for line in cli.stderr.splitlines() if "unknown field `speeed`" in line)
    assert "expected one of `speed`" in serde_line
    assert serde_line.strip() in str(py_err.value)


def test_a_value_out_of_range_names_the_field():
    with pytest.raises(ValueError, match=r"config field `v_target` = 5 outside \[0, 2\]"):
        hexapod.HexapodEnv("walk", v_target=5.0)


def test_a_key_used_both_as_value_and_table_is_refused():
    with pytest.raises(ValueError, match="`reward` is set to a value and also used as a table"):
        hexapod.HexapodEnv("walk", **{"reward": 1.0, "reward.speed": 2.0})


def test_the_task_argument_and_the_task_key_must_agree():
    with pytest.raises(ValueError, match="contradicts"):
        hexapod.HexapodEnv("walk", config={"task": "avoid-pit"})
