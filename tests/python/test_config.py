"""refinery.load_config: the CLI's strict reader, and overrides checked as strictly."""

import subprocess

import pytest

import refinery


def test_unknown_key_is_a_config_error_with_the_clis_message(tmp_path, examples, cli):
    config = tmp_path / "bad.yaml"
    text = (examples / "pick_place" / "scenario1.yaml").read_text()
    robot = examples / "models" / "pr2_lite" / "pr2_lite.urdf"
    config.write_text(text.replace("../models/pr2_lite/pr2_lite.urdf", str(robot))
                      + "refinment: {max_iterations: 3}\n")
    with pytest.raises(refinery.ConfigError) as error:
        refinery.load_config(config)
    message = str(error.value)
    assert str(config) in message and "refinment" in message
    assert ":15:" in message  # the line of the misspelt key
    cli_run = subprocess.run([cli, "check", str(config)], capture_output=True, text=True)
    assert cli_run.returncode == 2
    assert cli_run.stderr.strip() == "refinery: error: " + message


def test_overrides_replace_one_sampler_and_keep_the_rest(examples):
    config = refinery.load_config(examples / "pick_place" / "scenario1.yaml",
                                  overrides={"plugins": {"samplers": {"grasp_pose": {
                                      "plugin": "ring", "radius": 0.12}}}, "seed": 4})
    assert config.samplers == {"grasp_pose": "ring", "putdown_pose": "baseline",
                               "base_pose": "baseline"}
    assert config.seed == 4


def test_an_unknown_override_key_names_the_file_and_the_key(examples):
    file = examples / "pick_place" / "scenario1.yaml"
    with pytest.raises(refinery.ConfigError, match=r"scenario1\.yaml.*refinement.*max_iteratons"):
        refinery.load_config(file, overrides={"refinement": {"max_iteratons": 3}})
    with pytest.raises(refinery.ConfigError, match="max_iterations"):
        refinery.load_config(file, overrides={"refinement": {"max_iterations": "many"}})


def test_an_unknown_python_sampler_setting_names_its_key(examples):
    config = refinery.load_config(examples / "pick_place" / "scenario1_randomized.yaml",
                                  overrides={"plugins": {"samplers": {"grasp_pose": {
                                      "plugin": "ring", "radius": 0.1, "radios": 2}}}})
    with pytest.raises(refinery.ConfigError, match=r"radios.*(radius|valid)"):
        refinery.run(config)


def test_a_missing_file_is_a_config_error():
    with pytest.raises(refinery.ConfigError, match="no_such_config.yaml"):
        refinery.load_config("no_such_config.yaml")
