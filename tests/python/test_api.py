"""The rest of the API: the robot model, PDDL planning, samplers made by the loader."""

import numpy as np
import pytest

import refinery


@pytest.fixture(scope="module")
def robot():
    from conftest import EXAMPLES
    return refinery.RobotModel(str(EXAMPLES / "models" / "pr2_lite" / "pr2_lite.urdf"))


def test_the_model_has_groups_and_forward_kinematics(robot):
    assert any("arm" in name for name in robot.groups)
    q = robot.default_positions
    assert q.shape == (len(robot.variable_names),)
    poses = robot.fk(q)
    assert set(poses) == set(robot.links)
    assert all(pose.shape == (4, 4) for pose in poses.values())
    assert np.array_equal(robot.link_pose(q, robot.links[-1]), poses[robot.links[-1]])
    with pytest.raises(ValueError, match="joint values"):
        robot.fk(np.zeros(len(q) + 1))
    with pytest.raises(refinery.ModelError, match="no_such_link"):
        robot.link_pose(q, "no_such_link")


def test_ik_reaches_a_pose_fk_gives(robot):
    q = robot.default_positions.copy()
    names, lower, upper = robot.variable_names, robot.lower_limits, robot.upper_limits
    for name in robot.groups["left_arm"]:  # a reachable target: FK of another configuration
        i = names.index(name)
        q[i] = 0.5 * (lower[i] + upper[i]) + 0.1
    tip = robot.tip_link("left_arm")
    target = robot.link_pose(q, tip)
    solution = robot.ik("left_arm", target, rng_seed=1)
    assert solution is not None
    assert np.allclose(robot.link_pose(solution, tip), target, atol=1e-3)
    unreachable = target.copy()
    unreachable[:3, 3] += [5.0, 0.0, 0.0]
    assert robot.ik("left_arm", unreachable, rng_seed=1) is None


def test_a_bad_urdf_is_a_model_error(tmp_path):
    urdf = tmp_path / "bad.urdf"
    urdf.write_text("<robot name='x'><link name='a'/><joint name='j' type='revolute'>"
                    "<parent link='a'/><child link='b'/></joint></robot>")
    with pytest.raises(refinery.ModelError, match="bad.urdf"):
        refinery.RobotModel(str(urdf))


DOMAIN = """(define (domain lights) (:requirements :strips)
  (:predicates (on ?l) (off ?l))
  (:action switch :parameters (?l) :precondition (off ?l) :effect (and (on ?l) (not (off ?l)))))"""
PROBLEM = """(define (problem two) (:domain lights) (:objects a b)
  (:init (off a) (off b)) (:goal (and (on a) (on b))))"""


def test_plan_pddl_plans_and_refuses_bad_pddl(tmp_path):
    domain, problem = tmp_path / "domain.pddl", tmp_path / "problem.pddl"
    domain.write_text(DOMAIN)
    problem.write_text(PROBLEM)
    result = refinery.plan_pddl(str(domain), str(problem))
    assert result["status"] == "solved"
    assert sorted(result["plan"]) == ["(switch a)", "(switch b)"]
    bad = tmp_path / "bad.pddl"
    bad.write_text(DOMAIN.replace("(off ?l) :effect", "(dark ?l) :effect"))
    with pytest.raises(refinery.PddlError, match="bad.pddl"):
        refinery.plan_pddl(str(bad), str(problem))


def test_make_sampler_gives_cpp_and_python_samplers_alike():
    context = refinery.SampleContext("grasp_pose", refinery.Bounds(-0.15 * np.ones(3),
                                                                   0.15 * np.ones(3)), "can1")
    for name in ("uniform", "ring"):
        sampler = refinery.make_sampler(name)
        value = sampler.sample(context, refinery.Rng(4))
        assert value.shape == (3,) and context.bounds.contains(value)
        again = sampler.sample(context, refinery.Rng(4))
        assert np.array_equal(value, again)
    with pytest.raises(refinery.PluginError, match="no_such_sampler"):
        refinery.make_sampler("no_such_sampler")
