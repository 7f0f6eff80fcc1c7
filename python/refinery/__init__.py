"""Refinery from Python: task and motion planning by plan refinement with learned samplers.

The same concepts as the ``refinery`` CLI, on top of the same C++ core::

    import refinery
    cfg = refinery.load_config("examples/pick_place/scenario1.yaml")
    result = refinery.run(cfg, seed=3)          # what `refinery run --json` writes
    result.solved, result.plan, result.final_refinement.mp_calls
    result.trajectories[0].waypoints            # numpy array, one row per waypoint

Samplers can be written in Python: subclass ``ParameterSampler`` (or ``LearnableSampler``),
``register_sampler("my_ring", MyRing)``, and name ``{plugin: my_ring}`` in a config (or in
``load_config(..., overrides=...)``). See docs/python.md.

Errors are ``refinery.Error`` and its kinds (``ConfigError``, ``PluginError``,
``ModelError``, ``PddlError``), with the message the CLI prints. A long call (run, train,
bench, plan_pddl) releases the GIL; Ctrl-C stops it at its cancel points and raises
KeyboardInterrupt.
"""

import os as _os

import numpy as _np

from . import _refinery
from ._refinery import (  # noqa: F401  (the public API)
    Bounds,
    CollisionChecker,
    Config,
    ConfigError,
    Error,
    ModelError,
    PddlError,
    PlanParameter,
    PlanStep,
    PluginError,
    RobotModel,
    Rng,
    SampleContext,
    Sampler,
    Scene,
    SceneState,
    make_sampler,
    plan_pddl,
    plugins,
)

__version__ = _refinery.__version__

# name -> the class (or any callable) that makes the sampler; read by the C++ side each
# time a run, a training or a bench creates its plugin loader.
_registered_samplers = {}


class ParameterSampler:
    """Base of a sampler written in Python.

    ``sample(context, rng)`` returns a value inside ``context.bounds`` (a numpy array of
    ``context.bounds.dimension`` numbers); draw only from ``rng`` so that runs stay
    reproducible. ``settings`` lists the keys a config may give the sampler, with their
    defaults: they are passed to ``__init__`` as keyword arguments, and any other key is a
    ConfigError naming its line. For backtracking refinement, return True from
    ``can_enumerate`` and list the values in ``enumerate(context)``.
    """

    settings = {}

    def sample(self, context, rng):
        raise NotImplementedError(type(self).__qualname__ + ".sample(context, rng)")

    def can_enumerate(self):
        return False

    def enumerate(self, context):
        raise PluginError(type(self).__qualname__ + " cannot enumerate its values")


class LearnableSampler(ParameterSampler):
    """Base of a Python sampler trained by policy gradient (``refinery.train``).

    The trainer calls ``observe(reward)`` after each of its samples and ``update(step_size)``
    at the end of every episode; ``save()`` returns the weights as
    ``{"features": [...], "theta": {type: [...]}}`` (written to the weights file) and
    ``load(weights, source)`` takes them back, raising ConfigError naming ``source`` when
    they do not fit. ``log_density(context, x)`` is the unnormalised log q(x).
    """

    def observe(self, reward):
        raise NotImplementedError

    def update(self, step_size):
        raise NotImplementedError

    def log_density(self, context, x):
        raise NotImplementedError

    def save(self):
        raise NotImplementedError

    def load(self, weights, source):
        raise NotImplementedError


def register_sampler(name, factory):
    """Makes ``{plugin: name}`` in a config create ``factory(**settings)`` (a subclass of
    ParameterSampler). Found before any plugin library's sampler of the same name."""
    if not isinstance(name, str) or not name:
        raise TypeError("register_sampler: the name must be a non-empty string")
    if not callable(factory):
        raise TypeError("register_sampler: the factory must be a class or a callable")
    _registered_samplers[name] = factory


def unregister_sampler(name):
    _registered_samplers.pop(name, None)


class Record:
    """Read-only attribute access to the fields of a result (``record.solved``); ``json``
    is the plain data, as the CLI writes it."""

    def __init__(self, fields):
        self.__dict__["_fields"] = fields

    def __getattr__(self, name):
        try:
            return self._fields[name]
        except KeyError:
            raise AttributeError(name) from None

    def __setattr__(self, name, value):
        raise AttributeError("results are read-only")

    def __getitem__(self, name):
        return self._fields[name]

    def __contains__(self, name):
        return name in self._fields

    def keys(self):
        return self._fields.keys()

    def __repr__(self):
        shown = ", ".join(f"{k}={v!r}" for k, v in self._fields.items()
                          if not isinstance(v, (list, dict, _np.ndarray, Record)))
        return f"<{type(self).__name__} {shown}>"


class RunResult(Record):
    """What ``refinery.run`` returns: the fields of ``refinery run --json`` (solved, status,
    message, seed, plan, task_plans, wall_time_s, facts, final_refinement,
    all_refinements, parameters, history, trajectories), with numpy arrays for the vectors.
    The original data is in ``json``."""


def _run_result(data):
    fields = dict(data)
    fields["final_refinement"] = Record(data["final_refinement"])
    fields["all_refinements"] = Record(data["all_refinements"])
    fields["parameters"] = {
        name: Record({"type": p["type"], "value": _np.asarray(p["value"], dtype=float),
                      "fixed": p["fixed"]})
        for name, p in data["parameters"].items()}
    trajectories = []
    for piece in data["trajectories"]:
        t = dict(piece)
        dof = len(piece["joint_names"])
        t["waypoints"] = _np.asarray(piece["waypoints"], dtype=float).reshape(-1, dof)
        t["times"] = None if piece["times"] is None else _np.asarray(piece["times"], dtype=float)
        trajectories.append(Record(t))
    fields["trajectories"] = trajectories
    fields["json"] = data
    return RunResult(fields)


def _config(config):
    return config if isinstance(config, Config) else load_config(config)


def load_config(file, overrides=None):
    """Reads and checks a run config, as the CLI does (unknown keys are a ConfigError
    naming file, line and key). ``overrides`` is a nested dict merged key by key into the
    file's mapping and checked as strictly; a sampler entry with another ``plugin`` replaces
    the file's entry whole, e.g. ``{"plugins": {"samplers": {"grasp_pose": {"plugin":
    "my_ring"}}}}``."""
    return _refinery.load_config(_os.fspath(file), overrides)


def run(config, seed=None, time_limit=0.0, weights=None, html=None, validate_with=None):
    """One run of the TAMP loop: ``refinery run CONFIG --json`` as a RunResult. ``seed``
    defaults to the config's; ``time_limit`` (seconds, 0: the config's) bounds the whole
    call; ``weights`` replaces the config's ``weights:`` file; ``html`` writes the 3-D
    replay of the run into that file (atomically), the page of ``refinery run --html``;
    ``validate_with`` (a collision plugin, e.g. "fcl") re-checks every final trajectory
    densely, as ``--validate-with``: the result then has ``validated`` (bool),
    ``validated_with`` and ``validation`` (what was checked, or the first failure)."""
    return _run_result(_refinery.run(_config(config), seed, float(time_limit),
                                     None if weights is None else _os.fspath(weights),
                                     None if html is None else _os.fspath(html),
                                     validate_with))


def train(config, out=None, seed=None, time_limit=0.0, progress=None):
    """``refinery train``: trains the config's learnable samplers from theta = 0 and writes
    the weights file ``out`` (when given). ``progress(report)`` is called after every
    training problem. Returns a Record: rewards (R(xi) of every episode, in order),
    episodes, stats, updates, problems_done, timed_out, weights (sampler key -> saved
    weights), first/last_quarter_mean_reward."""
    return Record(_refinery.train(_config(config), None if out is None else _os.fspath(out),
                                  seed, float(time_limit), progress))


def plan_motion(robot, group=None, scene=None, request=None, start=None, goal=None, srdf=None,
                planner="ompl", planner_settings=None, collision="bullet",
                collision_settings=None, validate_with=None, seed=1, time_limit=0.0):
    """``refinery motion``: one motion of one joint group (docs/motion-queries.md).
    ``scene`` is a Refinery scene file or a MoveIt PlanningScene YAML, ``request`` a MoveIt
    MotionPlanRequest YAML; ``group`` overrides its group_name; ``start`` and ``goal`` (the
    group's values, array-like) override its start and goal. ``planner_settings`` and
    ``collision_settings`` are the plugins' settings as dicts. Returns a Record: status,
    solved, group, variables, planning_time_s, states_checked, path_length, path (numpy,
    one row per waypoint), message, and validated / validation with ``validate_with``."""
    def path_or_none(p):
        return None if p is None else _os.fspath(p)

    def values(q):
        return None if q is None else _np.asarray(q, dtype=float).reshape(-1)

    data = _refinery._plan_motion(_os.fspath(robot), group, path_or_none(scene),
                                  path_or_none(request), values(start), values(goal),
                                  path_or_none(srdf), planner, planner_settings, collision,
                                  collision_settings, validate_with, int(seed),
                                  float(time_limit))
    fields = dict(data)
    fields["path"] = _np.asarray(data["path"], dtype=float).reshape(-1, len(data["variables"]))
    return Record(fields)


def bench(config, out, quick=False, jobs=1, time_limit=0.0):
    """``refinery bench``: the paper's Table I. Writes runs.jsonl, table1.md, table1.csv and
    table1.svg (and the trained weights) into ``out`` and returns the table's rows as
    Records."""
    rows = _refinery.bench(_os.fspath(config), _os.fspath(out), bool(quick), int(jobs),
                           float(time_limit))
    return [Record(row) for row in rows]
