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
    arm = next(name for name in robot.groups if "arm" in name)
    q = robot.default_positions.copy()
    lower, upper = robot.lower_limits, robot.upper_limits
    names = robot.variable_names
    for name in robot.groups[arm]:  # a reachable target: FK of another arm configuration
        i = names.index(name)
        q[i] = 0.5 * (lower[i] + upper[i]) if np.isfinite(lower[i]) else 0.3
    solution = robot.ik(arm, target_of(robot, arm, q), rng_seed=1)
    assert solution is not None
    assert np.allclose(target_of(robot, arm, solution), target_of(robot, arm, q), atol=1e-3)


def target_of(robot, arm, q):
    # The group's tip: the last link of its chain moves with its last variable.
    poses = robot.fk(q)
    return poses[tip_link(robot, arm)]


def tip_link(robot, arm):
    q0 = robot.default_positions
    last = robot.variable_names.index(robot.groups[arm][-1])
    q1 = q0.copy()
    q1[last] += 0.1
    moved = [l for l in robot.links if not np.allclose(robot.fk(q0)[l], robot.fk(q1)[l])]
    return moved[-1]


def test_a_bad_urdf_is_a_model_error(tmp_path):
    urdf = tmp_path / "bad.urdf"
    urdf.write_text("<robot name='x'><link name='a'/><joint name='j' type='revolute'>"
                    "<parent link='a'/><child link='b'/></joint></robot>")
    with pytest.raises(refinery.ModelError, match="bad.urdf"):
        refinery.RobotModel(str(urdf))


def test_plan_pddl_plans_and_refuses_bad_pddl(examples, tmp_path):
    data = examples.parent / "tests" / "reliability" / "data"
    result = refinery.plan_pddl(str(data / "switches_domain.pddl"),
                                str(data / "switches_problem.pddl"))
    assert result["status"] == "solved" and result["plan"]
    bad = tmp_path / "bad.pddl"
    bad.write_text("(define (domain d) (:predicates (p)) (:action a :parameters () "
                   ":precondition (q) :effect (p)))")
    with pytest.raises(refinery.PddlError, match="bad.pddl"):
        refinery.plan_pddl(str(bad), str(data / "switches_problem.pddl"))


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
