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
    thresholds = {"klinotaxis_reversal_rate": 0.05, "far_distance": 120.0}
    tuned = evodyn.analyze_behavior(genome, starts=3, seed=2, overrides={"task.duration": 8}, criteria=thresholds)
    assert tuned == printed("behavior", "--genome", path, "--starts", 3, "--seed", 2, "--set", "task.duration=8",
                            "--criterion", "klinotaxis_reversal_rate=0.05", "--criterion", "far_distance=120")
    assert tuned["criteria"]["far_distance"] == 120.0
    with pytest.raises(evodyn.Error, match="unknown behaviour criterion 'speed'"):
        evodyn.analyze_behavior(genome, criteria={"speed": 1.0})


def test_analyses_refuse_a_genome_of_the_other_task(chemotaxis_run, walker_run):
    with pytest.raises(evodyn.Error, match="gait analysis needs a walker, walker3d or leg genome"):
        evodyn.analyze_gait(evodyn.Genome.load(chemotaxis_run / "best.json"))
    with pytest.raises(evodyn.Error, match="not a chemotaxis genome"):
        evodyn.analyze_behavior(evodyn.Genome.load(walker_run / "best.json"))


def test_a_scripted_gait_is_the_cli_report_on_either_insect():
    planar = evodyn.scripted_gait(evodyn.Config.defaults("walker", {"task.fallen_stance": "slide"}),
                                  period=5.5, duty=0.6, duration=40)
    assert planar == printed("scripted", "--period", 5.5, "--duty", 0.6, "--duration", 40, "--fallen-stance", "slide")
    assert planar["fallen_stance"] == "slide" and "physical" not in planar
    physical = evodyn.scripted_gait(evodyn.Config.defaults("walker3d", {"task.min_double_stance": 0}), gait="pronk",
                                    period=6, duty=0.5, duration=30, threads=2)
    assert physical == printed("scripted", "--task", "walker3d", "--set", "task.min_double_stance=0", "--gait", "pronk",
                               "--period", 6, "--duty", 0.5, "--duration", 30, "--threads", 1)
    assert physical["physical"]["falls"] >= 1  # every foot up at once: the belly comes down


def test_a_scripted_gait_needs_an_insect():
    with pytest.raises(evodyn.Error, match=r"\(task walker or walker3d\), not task chemotaxis"):
        evodyn.scripted_gait(evodyn.Config.defaults("chemotaxis"), period=6, duty=0.5)
    with pytest.raises(evodyn.Error, match="gallop"):
        evodyn.scripted_gait(evodyn.Config.defaults("walker"), gait="gallop", period=6, duty=0.5)
