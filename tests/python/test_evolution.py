"""A run from Python makes the run folder `evodyn evolve` makes, stepped, stopped or whole."""
import signal

import pandas as pd
import pytest

import evodyn
from conftest import CHEMOTAXIS, config_path, sets
from conftest import evodyn as cli

def numbers(log):
    """Wall time is the only column that differs between identical runs."""
    return log.drop(columns=["seconds"])


def same_run(folder, cli_folder):
    pd.testing.assert_frame_equal(numbers(pd.read_csv(folder / "log.csv")),
                                  numbers(pd.read_csv(cli_folder / "log.csv")))
    for name in ("best.json", "structures.json", "config.toml", "dpe.log"):
        assert (folder / name).read_bytes() == (cli_folder / name).read_bytes(), name


def test_a_whole_run_is_the_cli_run(chemotaxis_run, tmp_path):
    config = evodyn.Config.load(config_path("chemotaxis"), CHEMOTAXIS)
    run = evodyn.Evolution(config, out=tmp_path / "run", threads=2)
    seen = []
    summary = run.run(callback=seen.append)
    assert summary["finished"] and run.finished
    assert [s["generations"] for s in seen] == list(range(1, len(seen) + 1))
    assert [s["finished"] for s in seen] == [False] * (len(seen) - 1) + [True]
    same_run(tmp_path / "run", chemotaxis_run)
    assert list(run.log.columns) == list(pd.read_csv(chemotaxis_run / "log.csv").columns)
    assert run.best.parameters == evodyn.Genome.load(chemotaxis_run / "best.json").parameters


def test_a_step_is_one_generation(tmp_path):
    config = evodyn.Config.load(config_path("chemotaxis"), CHEMOTAXIS)
    run = evodyn.Evolution(config, out=tmp_path / "run", threads=1)
    first = run.step()
    assert first["generations"] == 1 and not first["finished"]
    assert len(run.log) == 1
    assert run.best.error == run.log["best_ever"].iloc[0]


def test_the_log_holds_the_numbers_of_log_csv(chemotaxis_run, tmp_path):
    config = evodyn.Config.load(config_path("chemotaxis"), CHEMOTAXIS)
    run = evodyn.Evolution(config, out=tmp_path / "run", threads=2)
    run.run()
    lines = (tmp_path / "run" / "log.csv").read_text().splitlines()
    header = lines[0].split(",")
    for row, line in zip(run.log.itertuples(index=False), lines[1:]):
        assert list(row) == [float(field) for field in line.split(",")], header


def test_ctrl_c_stops_between_generations_and_the_run_resumes(chemotaxis_run, tmp_path):
    config = evodyn.Config.load(config_path("chemotaxis"), CHEMOTAXIS)
    run = evodyn.Evolution(config, out=tmp_path / "run", threads=2)
    with pytest.raises(KeyboardInterrupt):
        run.run(callback=lambda summary: signal.raise_signal(signal.SIGINT))
    assert len(run.log) == 1 and not run.finished
    resumed = evodyn.Evolution.resume(tmp_path / "run", threads=1)
    assert resumed.run()["finished"]
    same_run(tmp_path / "run", chemotaxis_run)


def test_a_folder_that_holds_a_run_is_refused(chemotaxis_run):
    config = evodyn.Config.load(config_path("chemotaxis"), CHEMOTAXIS)
    with pytest.raises(evodyn.Error, match=str(chemotaxis_run)):
        evodyn.Evolution(config, out=chemotaxis_run).step()
    with pytest.raises(evodyn.Error, match="checkpoint.json"):
        evodyn.Evolution.resume(chemotaxis_run / "no_such_run")


def test_a_run_started_around_a_genome_is_the_cli_run(walker_run, tmp_path):
    """run.from in the config is `evodyn evolve --from`: a planar walker fine-tuned on the 3-D insect."""
    tiny = {"task.duration": 2.0, "ga.population_size": 4, "ga.total_trials": 8, "ga.structures_saved": 2,
            "run.final_candidates": 1, "run.rescore_draws": 0}
    genome = walker_run / "best.json"
    cli("evolve", "--config", config_path("walker3d_finetune"), *sets(tiny), "--from", genome, "--threads", 2,
        "--quiet", "--out", tmp_path / "cli")
    config = evodyn.Config.load(config_path("walker3d_finetune"), {**tiny, "run.from": str(genome)})
    evodyn.Evolution(config, out=tmp_path / "py", threads=2).run()
    same_run(tmp_path / "py", tmp_path / "cli")
    assert (tmp_path / "py" / "from.json").read_bytes() == genome.read_bytes()
