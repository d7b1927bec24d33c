"""Analyses from Python are the CLI's JSON."""
import json

import pytest

import evodyn
from conftest import evodyn as cli


def printed(*args):
    return json.loads(cli("analyze", *args, "--json").stdout)


def test_gait_over_several_walks_is_the_cli_report(walker_run):
    path = walker_run / "best.json"
    genome = evodyn.Genome.load(path)
    report = evodyn.analyze_gait(genome, walks=3, seed=4)
    assert report == printed("gait", "--genome", path, "--walks", 3, "--seed", 4)
    assert report["walks"]["count"] == 3


def test_gait_settings_reach_the_walk(walker_run):
    path = walker_run / "best.json"
    genome = evodyn.Genome.load(path)
    report = evodyn.analyze_gait(genome, lesion=True, duration=4.0, transient=1.0, tolerance=0.2)
    assert report == printed("gait", "--genome", path, "--lesion", "--duration", 4, "--transient", 1,
                             "--tolerance", 0.2)
    assert report["sensors"] is False and report["duration"] == 4.0


def test_behavior_is_the_cli_report(chemotaxis_run):
    path = chemotaxis_run / "best.json"
    genome = evodyn.Genome.load(path)
    report = evodyn.analyze_behavior(genome, starts=3, seed=2, overrides={"task.duration": 8})
    assert report == printed("behavior", "--genome", path, "--starts", 3, "--seed", 2, "--set", "task.duration=8")
    assert len(report["trials"]) == 3


def test_analyses_refuse_a_genome_of_the_other_task(chemotaxis_run, walker_run):
    with pytest.raises(evodyn.Error, match="gait analysis needs a walker, walker3d or leg genome"):
        evodyn.analyze_gait(evodyn.Genome.load(chemotaxis_run / "best.json"))
    with pytest.raises(evodyn.Error, match="not a chemotaxis genome"):
        evodyn.analyze_behavior(evodyn.Genome.load(walker_run / "best.json"))
