"""A sampler written in Python, named in a config like any plugin."""

import os
import signal

import numpy as np
import pytest

import refinery

RING = {"plugins": {"samplers": {"grasp_pose": {"plugin": "ring"}}}}


def randomized(examples, overrides):
    return refinery.load_config(examples / "pick_place" / "scenario1_randomized.yaml",
                                overrides=overrides)


def test_the_example_ring_sampler_solves_scenario_1(examples):
    result = refinery.run(randomized(examples, RING))
    assert result.solved
    grasps = [p for p in result.parameters.values() if p.type.startswith("grasp_pose")]
    assert grasps
    for grasp in grasps:  # a ring of 10 cm: the value came from the Python sampler
        assert np.hypot(grasp.value[0], grasp.value[1]) == pytest.approx(0.10, abs=1e-9)


def test_the_discrete_ring_serves_backtracking(examples):
    config = refinery.load_config(examples / "pick_place" / "scenario1.yaml", overrides={
        "plugins": {"samplers": {"grasp_pose": {"plugin": "ring", "approaches": 8}}}})
    assert refinery.run(config).solved


class Recorder(refinery.ParameterSampler):
    """Records what it is given; samples the centre of the bounds"""
    contexts = []

    def sample(self, context, rng):
        Recorder.contexts.append({
            "parameter": context.parameter, "type": context.type, "target": context.target,
            "lower": context.bounds.lower, "upper": context.bounds.upper,
            "frame": context.frame, "bodies": [b.name for b in context.scene.bodies],
            "target_pose": context.state.pose(context.target),
            "steps": [s.text for s in context.steps],
            "own": context.parameters[context.index].name})
        return 0.5 * (context.bounds.lower + context.bounds.upper)


def test_a_python_sampler_gets_the_context_a_cpp_one_gets(examples):
    refinery.register_sampler("recorder", Recorder)
    Recorder.contexts.clear()
    refinery.run(randomized(examples, {"plugins": {"samplers": {
        "grasp_pose": {"plugin": "recorder"}}}, "refinement": {"max_iterations": 3,
                                                              "max_replans": 0}}))
    assert Recorder.contexts
    seen = Recorder.contexts[0]
    assert seen["type"].startswith("grasp_pose") and seen["own"] == seen["parameter"]
    assert seen["lower"].shape == (3,) and np.all(seen["lower"] < seen["upper"])
    assert seen["frame"].shape == (4, 4) and seen["target_pose"].shape == (4, 4)
    assert seen["target"] in seen["bodies"]
    assert any(seen["parameter"] in step for step in seen["steps"])


class Broken(refinery.ParameterSampler):
    def sample(self, context, rng):
        raise ValueError("my sampler is broken")


class WrongSize(refinery.ParameterSampler):
    def sample(self, context, rng):
        return np.zeros(7)


class Interrupting(refinery.ParameterSampler):
    """Presses Ctrl-C on its second sample"""
    calls = 0

    def sample(self, context, rng):
        Interrupting.calls += 1
        if Interrupting.calls == 2:
            os.kill(os.getpid(), signal.SIGINT)
        return 0.5 * (context.bounds.lower + context.bounds.upper)


def one_sampler(examples, name, factory):
    refinery.register_sampler(name, factory)
    return randomized(examples, {"plugins": {"samplers": {"grasp_pose": {"plugin": name}}}})


def test_a_python_exception_in_a_sampler_is_raised_as_itself(examples):
    with pytest.raises(ValueError, match="my sampler is broken"):
        refinery.run(one_sampler(examples, "broken", Broken))


def test_a_value_of_the_wrong_size_is_a_plugin_error(examples):
    with pytest.raises(refinery.PluginError, match="dimension 7"):
        refinery.run(one_sampler(examples, "wrong_size", WrongSize))


def test_a_class_that_is_no_sampler_is_a_plugin_error(examples):
    with pytest.raises(refinery.PluginError, match="not a refinery.ParameterSampler"):
        refinery.run(one_sampler(examples, "not_a_sampler", dict))


def test_ctrl_c_stops_a_run_with_keyboard_interrupt(examples):
    Interrupting.calls = 0
    with pytest.raises(KeyboardInterrupt):
        refinery.run(one_sampler(examples, "interrupting", Interrupting))
    assert Interrupting.calls == 2  # stopped at the next cancel point, not at the end
    # Python's own handler is back: the next Ctrl-C is Python's KeyboardInterrupt at once.
    with pytest.raises(KeyboardInterrupt):
        os.kill(os.getpid(), signal.SIGINT)
        for _ in range(100000):
            pass


def test_python_samplers_are_listed_with_the_plugins():
    listed = {(p["interface"], p["name"]): p for p in refinery.plugins()}
    assert listed[("sampler", "ring")]["library"] == "python:ring_sampler.RingGrasp"
    assert ("sampler", "uniform") in listed and ("domain", "pick_place") in listed
