"""evodyn.register_task: a task written in Python, evolved by the same GA as a shipped one."""
import signal
import subprocess
import sys

import numpy as np
import pytest

import evodyn
from conftest import config_path

F1 = {"ga.population_size": 50, "ga.total_trials": 1500, "run.rescore_draws": 3}


def sphere(x):
    return float(np.sum(x * x))


def test_a_python_sphere_evolves_as_de_jong_f1(tmp_path):
    evodyn.register_task("py_sphere", ["x1", "x2", "x3"], sphere, worst_error=3 * 5.12**2)
    text = config_path("dejong_f1").read_text().replace('name = "dejong_f1"', 'name = "py_sphere"')
    python = evodyn.Evolution(evodyn.Config.from_toml(text, F1), out=tmp_path / "py", threads=2)
    shipped = evodyn.Evolution(evodyn.Config.load(config_path("dejong_f1"), F1), out=tmp_path / "cxx", threads=2)
    python.run()
    shipped.run()
    columns = ["generation", "trials", "best", "mean", "std", "best_ever", "dpe_zooms"]
    assert python.log[columns].equals(shipped.log[columns])  # the same GA run, number for number
    assert python.best.error < 0.05
    assert python.best.parameters.keys() == {"x1", "x2", "x3"}


def test_a_seeded_task_is_reproducible_and_its_seeds_vary(tmp_path):
    seen = []

    def noisy(x, seed):
        seen.append(seed)
        return sphere(x) + np.random.default_rng(seed).normal()

    evodyn.register_task("py_noisy", [("a", "weight"), ("b", "threshold")], noisy, worst_error=100.0, seeded=True)
    config = evodyn.Config.defaults("py_noisy", {"ga.population_size": 10, "ga.total_trials": 30})
    logs = []
    for name in ("one", "two"):
        run = evodyn.Evolution(config, out=tmp_path / name, threads=1)
        run.run()
        logs.append(run.log)
    assert logs[0].drop(columns="seconds").equals(logs[1].drop(columns="seconds"))
    assert len(set(seen)) > 20  # each evaluation draws its own seed


def test_kinds_set_ranges_from_the_config(tmp_path):
    evodyn.register_task("py_kinds", [("tau", "time_constant"), "w"], lambda x: 0.0, worst_error=1.0)
    info = evodyn.info(evodyn.Config.defaults("py_kinds"))
    kinds = {p["name"]: p["kind"] for p in info["parameter_list"]}
    assert kinds == {"tau": "time_constant", "w": "weight"}


def test_errors_in_the_function_arrive_with_their_message(tmp_path):
    def broken(x):
        raise ValueError("no such gradient")

    evodyn.register_task("py_broken", ["x"], broken, worst_error=1.0)
    run = evodyn.Evolution(evodyn.Config.defaults("py_broken"), out=tmp_path / "b", threads=2)
    with pytest.raises(evodyn.Error, match="task 'py_broken': ValueError: no such gradient"):
        run.step()


def test_a_result_that_is_not_a_number_is_named(tmp_path):
    evodyn.register_task("py_text", ["x"], lambda x: "small", worst_error=1.0)
    with pytest.raises(evodyn.Error, match="returned 'small', not a number"):
        evodyn.Evolution(evodyn.Config.defaults("py_text"), out=tmp_path / "t").step()


def test_a_non_finite_error_counts_as_diverged(tmp_path):
    evodyn.register_task("py_nan", ["x"], lambda x: float("nan"), worst_error=7.0)
    run = evodyn.Evolution(evodyn.Config.defaults("py_nan", {"ga.population_size": 8}), out=tmp_path / "n")
    run.step()
    assert run.log["diverged"].iloc[0] == 8 and run.log["best"].iloc[0] == 7.0


def test_bad_declarations_raise():
    with pytest.raises(ValueError, match="unknown parameter kind 'gain'"):
        evodyn.register_task("py_bad", [("x", "gain")], sphere, worst_error=1.0)
    with pytest.raises(ValueError, match="is a shipped task"):
        evodyn.register_task("walker", ["x"], sphere, worst_error=1.0)
    with pytest.raises(TypeError, match="a parameter is a name or a"):
        evodyn.register_task("py_bad", [3], sphere, worst_error=1.0)


def test_ctrl_c_inside_the_function_stops_after_the_generation(tmp_path):
    calls = []

    def interrupted_once(x):
        calls.append(1)
        if len(calls) == 5:
            signal.raise_signal(signal.SIGINT)
        return sphere(x)

    evodyn.register_task("py_ctrl_c", ["x1", "x2", "x3"], interrupted_once, worst_error=100.0)
    config = evodyn.Config.defaults("py_ctrl_c", {"ga.population_size": 10, "ga.total_trials": 40})
    run = evodyn.Evolution(config, out=tmp_path / "stopped", threads=1)
    with pytest.raises(KeyboardInterrupt):
        run.run()
    assert len(run.log) == 1  # the generation finished and was checkpointed
    resumed = evodyn.Evolution.resume(tmp_path / "stopped")
    resumed.run()
    whole = evodyn.Evolution(config, out=tmp_path / "whole", threads=1)
    whole.run()
    assert resumed.log.drop(columns="seconds").equals(whole.log.drop(columns="seconds"))


def test_a_fresh_process_evolves_on_two_threads_without_deadlock(tmp_path):
    # The first evaluations of a new process reach numpy's C API from two workers at once.
    script = (
        "import evodyn\n"
        "evodyn.register_task('s', ['x1', 'x2'], lambda x: float((x * x).sum()), worst_error=60.0)\n"
        "c = evodyn.Config.defaults('s', {'ga.population_size': 40, 'ga.total_trials': 80})\n"
        f"evodyn.Evolution(c, out=r'{tmp_path}' + '/run' + __import__('sys').argv[1], threads=2).run()\n"
    )
    for k in range(3):
        done = subprocess.run([sys.executable, "-c", script, str(k)], capture_output=True, text=True, timeout=60)
        assert done.returncode == 0, done.stderr
