"""Shared fixtures: the built CLI, and tiny runs it evolves, so every test compares the Python
module with `evodyn` itself on the same inputs.

ctest sets PYTHONPATH (the built module), EVODYN_BINARY and EVODYN_SOURCE_DIR."""
import json
import os
import subprocess
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("EVODYN_SOURCE_DIR", Path(__file__).resolve().parents[2]))
CLI = os.environ.get("EVODYN_BINARY", str(SOURCE / "build" / "bin" / "evodyn"))

# A chemotaxis run of three small generations on short trials: seconds, not hours.
CHEMOTAXIS = {
    "task.duration": 10.0,
    "task.start_count": 2,
    "ga.population_size": 20,
    "ga.total_trials": 60,
    "ga.structures_saved": 4,
    "run.final_candidates": 2,
    "run.selection_draws": 3,
    "run.rescore_draws": 5,
}
WALKER = {
    "task.duration": 5.0,
    "ga.population_size": 6,
    "ga.total_trials": 6,
    "ga.structures_saved": 2,
    "run.final_candidates": 1,
    "run.rescore_draws": 0,
}


def sets(overrides):
    """The CLI's --set arguments for a dict of overrides."""
    args = []
    for key, value in overrides.items():
        args += ["--set", f"{key}={json.dumps(value)}"]
    return args


def evodyn(*args, check=True):
    """Runs the CLI; returns the finished process (stdout and stderr as text)."""
    done = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    if check and done.returncode != 0:
        raise AssertionError(f"evodyn {' '.join(map(str, args))}: {done.stderr}")
    return done


def config_path(name):
    return SOURCE / "configs" / f"{name}.toml"


def evolve_with_cli(name, overrides, out):
    evodyn("evolve", "--config", config_path(name), *sets(overrides), "--threads", 2, "--quiet", "--out", out)
    return out


@pytest.fixture(scope="session")
def chemotaxis_run(tmp_path_factory):
    return evolve_with_cli("chemotaxis", CHEMOTAXIS, tmp_path_factory.mktemp("cli") / "chemotaxis")


@pytest.fixture(scope="session")
def walker_run(tmp_path_factory):
    return evolve_with_cli("walker_reflexive", WALKER, tmp_path_factory.mktemp("cli") / "walker")
