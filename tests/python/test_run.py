"""refinery.run: the fields of `refinery run --json`, numpy trajectories, and the same
result as the CLI for the same config and seed."""

import json
import subprocess

import numpy as np
import pytest

import refinery


@pytest.fixture(scope="module")
def scenario1(request):
    from conftest import EXAMPLES
    return EXAMPLES / "pick_place" / "scenario1.yaml"


@pytest.fixture(scope="module")
def solved(scenario1):
    return refinery.run(refinery.load_config(scenario1), seed=3)


def test_a_run_is_solved_with_the_fields_of_run_json(solved):
    assert solved.solved and solved.status == "solved"
    assert solved.seed == 3
    assert solved.plan and all(step.startswith("(") for step in solved.plan)
    assert solved.final_refinement.mp_calls >= 1
    for field in ("message", "task_plans", "wall_time_s", "facts", "all_refinements",
                  "parameters", "trajectories"):
        assert field in solved


def test_trajectories_are_arrays_shaped_by_the_robots_groups(solved, examples):
    robot = refinery.RobotModel(str(examples / "models" / "pr2_lite" / "pr2_lite.urdf"))
    assert solved.trajectories
    for piece in solved.trajectories:
        assert isinstance(piece.waypoints, np.ndarray)
        assert piece.joint_names == robot.groups[piece.group]
        assert piece.waypoints.shape == (len(piece.times), len(robot.groups[piece.group]))
        assert np.all(np.diff(piece.times) >= 0)
    for parameter in solved.parameters.values():
        assert isinstance(parameter.value, np.ndarray)


def test_the_same_config_and_seed_give_the_clis_result(solved, scenario1, cli, tmp_path):
    out = tmp_path / "run.json"
    subprocess.run([cli, "run", str(scenario1), "--seed", "3", "--json", str(out)],
                   check=True, capture_output=True)
    expected = json.loads(out.read_text())
    assert solved.plan == expected["plan"]
    assert solved.final_refinement.mp_calls == expected["final_refinement"]["mp_calls"]
    assert solved.json["parameters"] == expected["parameters"]
    assert solved.json["final_refinement"]["samples"] == expected["final_refinement"]["samples"]
    for ours, theirs in zip(solved.trajectories, expected["trajectories"]):
        assert ours.waypoints.tolist() == theirs["waypoints"]


def test_a_run_is_reproducible_from_config_and_seed(solved, scenario1):
    again = refinery.run(str(scenario1), seed=3)
    assert again.json["parameters"] == solved.json["parameters"]
    assert again.plan == solved.plan


def test_the_run_config_must_have_its_weights_file(tmp_path, examples):
    config = tmp_path / "learned.yaml"
    text = (examples / "pick_place" / "scenario1_learned.yaml").read_text()
    config.write_text(text.replace("../models", str(examples / "models"))
                      .replace("weights/scenario1.yaml", str(tmp_path / "missing.yaml")))
    cfg = refinery.load_config(config)  # fine for training, which writes it
    with pytest.raises(refinery.ConfigError, match="missing.yaml"):
        refinery.run(cfg)


def test_html_writes_the_clis_replay_page_byte_for_byte(scenario1, cli, tmp_path):
    ours = tmp_path / "ours.html"
    result = refinery.run(str(scenario1), seed=3, html=ours)
    assert result.solved
    theirs = tmp_path / "theirs.html"
    subprocess.run([cli, "run", str(scenario1), "--seed", "3", "--html", str(theirs)],
                   check=True, capture_output=True)
    page = ours.read_bytes()
    assert b"<html" in page.lower() and page == theirs.read_bytes()
    # Written atomically: no temporary file is left beside it.
    assert sorted(p.name for p in tmp_path.iterdir()) == ["ours.html", "theirs.html"]


def test_validate_with_rechecks_the_trajectories_as_the_cli_does(scenario1, cli, tmp_path):
    result = refinery.run(str(scenario1), seed=3, validate_with="fcl")
    out = tmp_path / "run.json"
    subprocess.run([cli, "run", str(scenario1), "--seed", "3", "--validate-with", "fcl",
                    "--json", str(out)], check=True, capture_output=True)
    expected = json.loads(out.read_text())
    assert result.validated is True and result.validated_with == "fcl"
    assert result.validation.endswith("states collision-free")
    assert (result.validated, result.validated_with, result.validation) == \
        (expected["validated"], expected["validated_with"], expected["validation"])
    assert "validated" not in refinery.run(str(scenario1), seed=3)


def test_validate_with_an_unknown_plugin_is_the_clis_error(scenario1):
    with pytest.raises(refinery.Error, match="no_such_collision"):
        refinery.run(str(scenario1), seed=3, validate_with="no_such_collision")
