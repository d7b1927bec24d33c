"""What the Python layer costs: the same evolution run through `evodyn evolve` and through
evodyn.Evolution.run() (which continues the run from its checkpoint each generation), timed by
wall clock, alternating, median of REPEATS. Prints one markdown row per config.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py [REPEATS]
"""
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import evodyn

SOURCE = Path(__file__).resolve().parents[1]
CLI = SOURCE / "build" / "bin" / "evodyn"
RUNS = {
    "walker_quick": {"ga.total_trials": 2000},
    "chemotaxis": {"ga.total_trials": 5000, "ga.population_size": 100},
}


def timed(action):
    start = time.perf_counter()
    action()
    return time.perf_counter() - start


def main():
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    scratch = Path(tempfile.mkdtemp())
    print("| config | generations | CLI: s per generation | Python: s per generation | Python / CLI |")
    print("|---|---|---|---|---|")
    for name, overrides in RUNS.items():
        config_file = SOURCE / "configs" / f"{name}.toml"
        sets = [arg for key, value in overrides.items() for arg in ("--set", f"{key}={value}")]
        cli, python = [], []
        generations = 0
        for k in range(repeats):
            out = scratch / f"{name}-cli-{k}"
            cli.append(timed(lambda: subprocess.run(
                [CLI, "evolve", "--config", config_file, *sets, "--threads", "2", "--quiet", "--out", out],
                check=True, capture_output=True)))
            run = evodyn.Evolution(evodyn.Config.load(config_file, overrides), out=scratch / f"{name}-py-{k}",
                                   threads=2)
            python.append(timed(run.run))
            generations = len(run.log)
        c, p = statistics.median(cli) / generations, statistics.median(python) / generations
        print(f"| {name} | {generations} | {c:.4f} | {p:.4f} | {p / c:.3f} |")
    shutil.rmtree(scratch)


if __name__ == "__main__":
    main()
