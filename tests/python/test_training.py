"""refinery.train with a Python learnable sampler, refinery.bench's Table I rows."""

import json

import numpy as np

import refinery

SHORT = {"problems": 2, "samples_per_problem": 8, "episode_length": 4, "step_size": 0.5}


def test_a_python_learnable_sampler_learns(examples, tmp_path):
    config = refinery.load_config(
        examples / "pick_place" / "scenario1_learned.yaml",
        overrides={"plugins": {"samplers": {"grasp_pose": {"plugin": "learned_ring"}}},
                   "training": SHORT})
    reports = []
    out = tmp_path / "weights.yaml"
    result = refinery.train(config, out=out, seed=2, progress=reports.append)
    assert result.problems_done == 2 and not result.timed_out
    assert len(result.rewards) == len(result.episodes) >= 2  # the reward trace
    # The curves' data: MP calls and whether the plan refined, per episode.
    assert all(isinstance(e["valid"], bool) and e["mp_calls"] >= 0 for e in result.episodes)
    assert sum(e["mp_calls"] for e in result.episodes) > 0
    assert any(e["valid"] for e in result.episodes)  # scenario 1 refines within 8 resamples
    assert result.warm_start_fits == []
    assert result.updates >= 1
    theta = result.weights["grasp_pose"]["theta"]
    assert any(np.any(np.asarray(w) != 0.0) for w in theta.values())  # from theta = 0
    assert [r["problems_done"] for r in reports][-1] == 2
    # The file holds the Python sampler's features and its trained theta.
    written = yaml_like_sections(out.read_text())
    assert "sector_0" in written["grasp_pose"] and "theta" in written["grasp_pose"]
    # The written file is a weights file a run takes back (load() of the Python sampler),
    # and scenario 1 solves with it.
    ran = refinery.run(config, weights=out)
    assert ran.status == "solved", ran.message


def yaml_like_sections(text):
    """The weights file's `samplers:` entries by name, each as its lines' text."""
    sections, name = {}, None
    for line in text.splitlines():
        if line.startswith("  ") and not line.startswith("   ") and line.strip().endswith(":"):
            name = line.strip()[:-1]
            sections[name] = ""
        elif name is not None and line.startswith("    "):
            sections[name] += line + "\n"
    return sections


def test_bench_returns_the_table_i_rows(examples, tmp_path):
    bench = tmp_path / "bench.yaml"
    scenario = (examples / "pick_place" / "scenario{N}_randomized.yaml").as_posix()
    bench.write_text(f"seed: 1\nscenarios: [1]\nenvironments: 1\nbatch_size: 1\n"
                     f"systems:\n  - {{name: R, config: \"{scenario}\"}}\n")
    rows = refinery.bench(bench, out=tmp_path / "out")
    assert [(r.system, r.scenario, r.n_envs) for r in rows] == [("R", 1, 1)]
    # The row is the one environment's run: solved (scenario 1, randomized refinement).
    runs = [json.loads(line) for line in
            (tmp_path / "out" / "runs.jsonl").read_text().splitlines()]
    assert len(runs) == 1 and runs[0]["solved"]
    assert rows[0].solved_pct == 100.0
    assert (tmp_path / "out" / "table1.csv").read_text().startswith("system,scenario")
    # The files of `refinery bench` (bench_outputs.h), the plot too.
    names = {p.name for p in (tmp_path / "out").iterdir() if p.is_file()}
    assert {"runs.jsonl", "table1.md", "table1.csv", "table1.svg"} <= names
    svg = (tmp_path / "out" / "table1.svg").read_text()
    assert "<svg" in svg and str(bench) in svg


def test_ctrl_c_stops_training_at_the_end_of_a_problem(examples):
    import os
    import signal

    import pytest
    import ring_sampler

    class Interrupting(ring_sampler.LearnedRing):
        pressed = False

        def sample(self, context, rng):
            if not Interrupting.pressed:
                Interrupting.pressed = True
                os.kill(os.getpid(), signal.SIGINT)
            return super().sample(context, rng)

    refinery.register_sampler("interrupting_ring", Interrupting)
    config = refinery.load_config(
        examples / "pick_place" / "scenario1_learned.yaml",
        overrides={"plugins": {"samplers": {"grasp_pose": {"plugin": "interrupting_ring"}}},
                   "training": dict(SHORT, problems=5)})
    reports = []
    with pytest.raises(KeyboardInterrupt):
        refinery.train(config, seed=2, progress=reports.append)
    # Ctrl-C came during the first of 5 problems: that problem was finished and reported,
    # then training stopped there, before the second.
    assert [(r["problems_done"], r["problems_total"]) for r in reports] == [(1, 5)]


def test_ctrl_c_in_a_bench_starts_no_new_run(examples, tmp_path):
    import json
    import signal
    import threading

    import pytest

    class PressOnce(refinery.ParameterSampler):
        pressed = False

        def sample(self, context, rng):
            if not PressOnce.pressed:
                PressOnce.pressed = True
                # To this thread (a bench worker), so that the handler has run when the
                # call returns: os.kill goes to the main thread, waiting in the bench's
                # join, which may take it only after the next run has started.
                signal.pthread_kill(threading.get_ident(), signal.SIGINT)
            return rng.uniform(context.bounds.lower, context.bounds.upper)

    refinery.register_sampler("press_once", PressOnce)
    text = (examples / "pick_place" / "scenario1_randomized.yaml").read_text()
    (tmp_path / "run1.yaml").write_text(
        text.replace("../models", str(examples / "models"))
        .replace("grasp_pose: {plugin: baseline}", "grasp_pose: {plugin: press_once}"))
    bench = tmp_path / "bench.yaml"
    bench.write_text("seed: 1\nscenarios: [1]\nenvironments: 3\nbatch_size: 3\n"
                     f"systems:\n  - {{name: P, config: \"{tmp_path.as_posix()}/run{{N}}.yaml\"}}\n")
    with pytest.raises(KeyboardInterrupt):
        refinery.bench(bench, out=tmp_path / "out", jobs=1)
    runs = [json.loads(line) for line in (tmp_path / "out" / "runs.jsonl").read_text().splitlines()]
    assert [r["status"] != "not_run" for r in runs] == [True, False, False]
