"""Bad input raises evodyn.Error with the CLI's one-line message, or TypeError; it never crashes."""
import json

import pytest

import evodyn
from conftest import config_path, evodyn as cli


def cli_error(*args):
    done = cli(*args, check=False)
    assert done.returncode == 1, done.stderr
    return done.stderr.strip().removeprefix("evodyn: error: ")


def test_error_is_an_exception_class():
    assert issubclass(evodyn.Error, Exception)


def test_an_out_of_range_override_has_the_cli_message():
    with pytest.raises(evodyn.Error) as raised:
        evodyn.Config.load(config_path("dejong_f1"), {"ga.mutation_rate": 2.0})
    expected = cli_error("info", "--config", config_path("dejong_f1"), "--set", "ga.mutation_rate=2.0")
    assert str(raised.value) == expected
    assert "ga.mutation_rate" in expected


def test_an_unknown_key_raises_naming_it():
    with pytest.raises(evodyn.Error, match="ga.no_such_key: unknown key"):
        evodyn.Config.load(config_path("dejong_f1"), {"ga.no_such_key": 1})


def test_a_missing_config_names_the_file(tmp_path):
    missing = tmp_path / "missing.toml"
    with pytest.raises(evodyn.Error) as raised:
        evodyn.Config.load(missing)
    assert str(raised.value) == cli_error("info", "--config", missing)


def test_wrong_argument_types_raise_type_error():
    with pytest.raises(TypeError):
        evodyn.Config.load(config_path("dejong_f1"), {"ga.mutation_rate": {"not": "a number"}})
    with pytest.raises(TypeError):
        evodyn.Config.load(42)
    with pytest.raises(TypeError):
        evodyn.score("best.json")


def test_a_genome_of_the_wrong_length_raises_the_cli_message(chemotaxis_run, tmp_path):
    genome = json.loads((chemotaxis_run / "best.json").read_text())
    genome["bits"] = genome["bits"][:-4]
    genome["parameters"] = genome["parameters"][:-1]
    short = tmp_path / "short.json"
    short.write_text(json.dumps(genome))
    with pytest.raises(evodyn.Error) as raised:
        evodyn.Genome.load(short)
    assert str(raised.value) == cli_error("score", "--genome", short, "--draws", 1)


def test_a_chemotaxis_trial_past_the_task_starts_raises(chemotaxis_run):
    genome = evodyn.Genome.load(chemotaxis_run / "best.json")
    with pytest.raises(evodyn.Error, match="the task has 2 starts"):
        evodyn.play(genome, trial=2)
