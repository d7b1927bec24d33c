"""A played trial's arrays hold the numbers of the CSV `evodyn replay` writes for it."""
import numpy as np
import pandas as pd

import evodyn
from conftest import evodyn as cli


def assert_same_columns(played, table):
    """Exact equality: the CSV holds each number in its shortest round-trip form."""
    assert list(played) == list(table.columns)
    for name in table.columns:
        assert played[name].dtype == np.float64
        np.testing.assert_array_equal(played[name], table[name].to_numpy(dtype=float), err_msg=name)


def test_a_chemotaxis_trial_is_its_rows_of_the_replay(chemotaxis_run, tmp_path):
    path = chemotaxis_run / "best.json"
    cli("replay", "--genome", path, "--seed", 3, "--out", tmp_path)
    table = pd.read_csv(tmp_path / "trajectory.csv", float_precision="round_trip")
    genome = evodyn.Genome.load(path)
    for trial in (0, 1):
        rows = table[table["trial"] == trial].reset_index(drop=True)
        assert_same_columns(evodyn.play(genome, trial=trial, seed=3), rows)
    neurons = [name.removeprefix("state_") for name in table.columns if name.startswith("state_")]
    assert neurons and all(f"output_{n}" in table.columns for n in neurons)


def test_a_lesioned_chemotaxis_trial_is_the_lesioned_replay(chemotaxis_run, tmp_path):
    path = chemotaxis_run / "best.json"
    cli("replay", "--genome", path, "--lesion", "--out", tmp_path)
    table = pd.read_csv(tmp_path / "trajectory.csv", float_precision="round_trip")
    genome = evodyn.Genome.load(path)
    lesioned = evodyn.play(genome, trial=1, lesion=True)
    assert_same_columns(lesioned, table[table["trial"] == 1].reset_index(drop=True))
    intensities = [name for name in lesioned if name.startswith("intensity_")]
    assert intensities
    assert not np.array_equal(lesioned["x"], evodyn.play(genome, trial=1)["x"])


def test_a_walk_is_its_replay_trace(walker_run, tmp_path):
    path = walker_run / "best.json"
    cli("replay", "--genome", path, "--starts", 2, "--seed", 5, "--out", tmp_path)
    genome = evodyn.Genome.load(path)
    for trial in (0, 1):
        played = evodyn.play(genome, trial=trial, seed=5)
        assert_same_columns(played, pd.read_csv(tmp_path / f"trace_{trial}.csv", float_precision="round_trip"))
    assert {"angle_L1", "foot_down_R3", "body_velocity"} <= set(played)


def test_a_walk_shows_each_neurons_input_state_and_output(walker_run):
    genome = evodyn.Genome.load(walker_run / "best.json")
    p = genome.parameters
    walk = evodyn.play(genome, trial=0, seed=5)
    # A step's input is the sensor weight times the leg angle the step began from (angle_input_scale 1).
    np.testing.assert_allclose(walk["input_L1.foot"][1:], p["ws[foot]"] * walk["angle_L1"][:-1], rtol=1e-12)
    # The paper's neuron: output = 1 / (1 + exp(theta - state)).
    np.testing.assert_allclose(walk["out_R2.forward"],
                               1 / (1 + np.exp(p["theta[forward]"] - walk["state_R2.forward"])), rtol=1e-12)
    lesioned = evodyn.play(genome, trial=0, seed=5, lesion=True)
    assert not lesioned["input_L1.foot"].any()
