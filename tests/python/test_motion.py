"""refinery.plan_motion: the CLI's `motion` from Python, on examples/motion (a MoveIt
PlanningScene and MotionPlanRequest for the Panda)."""

import numpy as np
import pytest

import refinery

READY_RIGHT = [-0.8, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
READY_LEFT = [0.8, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]


def panda(examples):
    return examples / "models/panda/panda.urdf"


def test_plans_the_moveit_request_around_the_pillar_and_fcl_finds_it_free(examples):
    r = refinery.plan_motion(panda(examples), group="arm",
                             scene=examples / "motion/panda_pillar_scene.yaml",
                             request=examples / "motion/panda_pillar_request.yaml",
                             validate_with="fcl")
    assert r.solved and r.status == "solved"
    assert r.validated is True
    assert r.path.shape[1] == 7
    assert r.path.shape[0] >= 3  # the straight line goes through the pillar
    np.testing.assert_allclose(r.path[0], READY_RIGHT)
    np.testing.assert_allclose(r.path[-1], READY_LEFT)


def test_start_and_goal_arrays_and_planner_settings_replace_the_request(examples):
    r = refinery.plan_motion(panda(examples), group="arm",
                             scene=examples / "motion/panda_pillar_scene.yaml",
                             start=np.array(READY_LEFT), goal=READY_RIGHT,
                             planner_settings={"planner": "RRTConnect", "time_limit": 2.0})
    assert r.solved
    np.testing.assert_allclose(r.path[0], READY_LEFT)
    np.testing.assert_allclose(r.path[-1], READY_RIGHT)


def test_a_goal_in_the_pillar_is_no_solution_and_a_bad_group_a_config_error(examples):
    r = refinery.plan_motion(panda(examples), group="arm",
                             scene=examples / "motion/panda_pillar_scene.yaml",
                             start=READY_RIGHT, goal=[0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])
    assert not r.solved and r.status == "invalid_goal"
    assert r.path.shape == (0, 7)
    with pytest.raises(refinery.ConfigError, match="has no group 'panda_arm'"):
        refinery.plan_motion(panda(examples),
                             request=examples / "motion/panda_pillar_request.yaml")


def test_collision_checker_answers_single_configurations_and_arrays(examples):
    checker = refinery.CollisionChecker(panda(examples), "arm",
                                        scene=examples / "motion/panda_pillar_scene.yaml")
    assert checker.variables == [f"panda_joint{i}" for i in range(1, 8)]
    into_pillar = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
    assert not checker.in_collision(READY_RIGHT)
    assert checker.in_collision(into_pillar)
    assert ("panda_hand", "pillar") in checker.contacts(into_pillar)
    assert checker.distance(into_pillar) < 0.0 < checker.distance(READY_RIGHT)
    many = np.array([READY_RIGHT, into_pillar, READY_LEFT])
    np.testing.assert_array_equal(checker.in_collision_many(many), [False, True, False])
    d = checker.distance_many(many)
    assert d.shape == (3,)
    assert d[0] == pytest.approx(checker.distance(READY_RIGHT))
    with pytest.raises(refinery.ConfigError, match="6 values for group 'arm', which has 7"):
        checker.in_collision(READY_RIGHT[:6])
