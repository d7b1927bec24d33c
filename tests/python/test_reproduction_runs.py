"""The reproduction runner reuses a finished run only when it is the run its options would make
(experiments/reproduction/runs.py)."""
import json
import subprocess
import sys

from conftest import CLI, SOURCE, sets

sys.path.insert(0, str(SOURCE / "experiments"))
from reproduction.runs import Evodyn, made_as  # noqa: E402

F1 = {"ga.population_size": 10, "ga.total_trials": 30, "ga.structures_saved": 2, "run.final_candidates": 1,
      "run.rescore_draws": 1}


def test_a_run_is_made_as_its_options_and_not_as_others(tmp_path):
    options = ["--config", "configs/dejong_f1.toml", "--seed", "3", *sets(F1)]
    subprocess.run([CLI, "evolve", *options, "--out", str(tmp_path / "run"), "--quiet"], cwd=SOURCE, check=True)
    checkpoint = json.loads((tmp_path / "run" / "checkpoint.json").read_text())
    evodyn = Evodyn(CLI, SOURCE)
    # info --json also describes the build (its "evaluation" section): not a config, never a difference.
    assert made_as(evodyn, checkpoint, options)
    assert not made_as(evodyn, checkpoint, [*options, "--set", "ga.mutation_rate=0.01"])
    assert not made_as(evodyn, checkpoint, ["--config", "configs/dejong_f1.toml", "--seed", "4", *sets(F1)])
