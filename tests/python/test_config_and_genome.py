"""Configs, info, genomes and scores: the CLI's numbers from the library the CLI uses."""
import json

import evodyn
from conftest import config_path, evodyn as cli


def test_overrides_act_as_the_cli_set():
    config = evodyn.Config.load(config_path("chemotaxis"), {"ga.mutation_rate": 0.008, "task.start_count": 3})
    values = config.as_dict()
    assert values["ga.mutation_rate"] == 0.008
    assert config["task.start_count"] == 3
    assert config["ga.population_size"] == 500  # the file's value, untouched
    assert config.task == "chemotaxis"
    assert "ga.mutation_rate" in config and "ga.no_such_key" not in config


def test_info_is_what_the_cli_prints():
    config = evodyn.Config.load(config_path("walker_reflexive"), {"ga.mutation_rate": 0.008})
    printed = json.loads(cli("info", "--config", config_path("walker_reflexive"), "--set", "ga.mutation_rate=0.008",
                             "--json").stdout)
    assert evodyn.info(config) == printed
    assert printed["ga"]["mutation_rate"] == 0.008 and printed["parameters"] > 0


def test_a_genome_reads_as_its_file(chemotaxis_run):
    genome = evodyn.Genome.load(chemotaxis_run / "best.json")
    saved = json.loads((chemotaxis_run / "best.json").read_text())
    assert list(genome.parameters) == saved["parameter_names"]
    assert list(genome.parameters.values()) == saved["parameters"]
    assert genome.bits == saved["bits"]
    assert genome.error == saved["fitness"]
    assert genome.task == "chemotaxis"


def test_a_saved_genome_is_the_same_file(chemotaxis_run, tmp_path):
    genome = evodyn.Genome.load(chemotaxis_run / "best.json")
    genome.save(tmp_path / "copy.json")
    assert (tmp_path / "copy.json").read_bytes() == (chemotaxis_run / "best.json").read_bytes()
    assert [p.name for p in tmp_path.iterdir()] == ["copy.json"]  # no temporary left behind


def test_score_is_what_the_cli_prints(chemotaxis_run):
    path = chemotaxis_run / "best.json"
    genome = evodyn.Genome.load(path)
    printed = json.loads(cli("score", "--genome", path, "--draws", 12, "--seed", 7, "--threads", 1, "--json").stdout)
    scored = evodyn.score(genome, draws=12, seed=7, threads=2)
    assert scored == printed
    assert scored["draws"] == 12 and scored["mean"] > 0


def test_score_overrides_and_as_evolved_reach_the_config(chemotaxis_run):
    path = chemotaxis_run / "best.json"
    genome = evodyn.Genome.load(path)
    printed = json.loads(cli("score", "--genome", path, "--draws", 4, "--as-evolved", "--set", "task.duration=5",
                             "--json").stdout)
    assert evodyn.score(genome, draws=4, as_evolved=True, overrides={"task.duration": 5}) == printed
    assert printed["mean"] != evodyn.score(genome, draws=4)["mean"]
