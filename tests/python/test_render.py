"""evodyn.render: the frames of `evodyn render` as numpy arrays, and the CLI's files when asked."""
import numpy as np
import pytest
from PIL import Image

import evodyn
from conftest import evodyn as cli

SMALL = {"width": 64, "height": 48, "fps": 10.0, "speed": 5.0, "duration": 2.0, "multisamples": 0}


def test_frames_are_the_cli_frames(walker_run, tmp_path):
    genome = evodyn.Genome.load(walker_run / "best.json")
    film = evodyn.render(genome, out=tmp_path / "py", frames_every=1, video=False, **SMALL)
    cli("render", "--genome", walker_run / "best.json", "--out", tmp_path / "cli", "--width", 64, "--height", 48,
        "--fps", 10, "--speed", 5, "--duration", 2, "--multisamples", 0, "--frames-every", 1, "--no-video")
    frames = film["frames"]
    assert frames.shape == (film["frame_count"], 48, 64, 3) and frames.dtype == np.uint8
    assert film["frame_count"] == 5  # 2 time units at 0.5 per frame, both ends
    np.testing.assert_allclose(film["times"], [0.0, 0.5, 1.0, 1.5, 2.0])
    for k in range(film["frame_count"]):
        from_cli = np.asarray(Image.open(tmp_path / "cli" / "frames" / f"frame_{k:05d}.png").convert("RGB"))
        np.testing.assert_array_equal(frames[k], from_cli)
    assert film["png_frames"] == 5 and film["filmstrip"].endswith("filmstrip.png")
    assert frames.std() > 0  # a drawn scene, not a blank buffer


def test_keep_spreads_the_kept_frames_evenly(walker_run):
    genome = evodyn.Genome.load(walker_run / "best.json")
    every = evodyn.render(genome, **SMALL)
    kept = evodyn.render(genome, keep=3, **SMALL)
    np.testing.assert_allclose(kept["times"], [0.0, 1.0, 2.0])
    np.testing.assert_array_equal(kept["frames"], every["frames"][[0, 2, 4]])


def test_without_a_folder_nothing_is_written(walker_run, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    film = evodyn.render(evodyn.Genome.load(walker_run / "best.json"), **SMALL)
    assert film["video"] is None and film["filmstrip"] is None and film["png_frames"] == 0
    assert list(tmp_path.iterdir()) == []


def test_too_many_frames_raise_before_filming(walker_run):
    genome = evodyn.Genome.load(walker_run / "best.json")
    with pytest.raises(evodyn.Error, match="keep=N"):
        evodyn.render(genome, width=4000, height=3000, fps=240.0, speed=0.01)


def test_a_lesion_needs_a_task_with_sensors(tmp_path):
    evodyn.register_task("flat", ["x"], lambda x: 0.0, worst_error=1.0)
    run = evodyn.Evolution(evodyn.Config.defaults("flat", {"ga.population_size": 4, "ga.total_trials": 4}),
                           out=tmp_path / "flat")
    run.run()
    with pytest.raises(evodyn.Error, match="lesion: task 'flat' has no task.sensors key"):
        evodyn.render(run.best, lesion=True)
