"""A finished run's archive (experiments/reproduction/archive.py) restores a folder that evodyn and
the report take as the finished run, without the population; a damaged archive is named in one line.

ctest sets EVODYN_BINARY and EVODYN_SOURCE_DIR."""
import json
import lzma
import os
import subprocess
import sys
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("EVODYN_SOURCE_DIR", Path(__file__).resolve().parents[2]))
CLI = os.environ.get("EVODYN_BINARY", str(SOURCE / "build" / "bin" / "evodyn"))
sys.path.insert(0, str(SOURCE / "experiments"))

from reproduction import archive, plan  # noqa: E402
from reproduction.runs import Evodyn, RunFolders  # noqa: E402

OPTIONS = ["--config", "configs/dejong_f1.toml", "--seed", "5", "--set", "ga.population_size=10",
           "--set", "ga.total_trials=60", "--set", "run.final_candidates=1", "--set", "run.rescore_draws=1"]


@pytest.fixture(scope="module")
def finished_run(tmp_path_factory):
    folder = tmp_path_factory.mktemp("runs") / "f1-seed5"
    subprocess.run([CLI, "evolve", *OPTIONS, "--out", str(folder), "--quiet"], cwd=SOURCE, check=True)
    return folder


def test_an_archive_holds_the_reports_files_and_drops_only_the_population(finished_run, tmp_path):
    path = tmp_path / "f1-seed5.json.xz"
    archive.save(finished_run, path)
    files = archive.unpack(path)
    for name in ("result.json", "best.json", "log.csv"):
        assert files[name] == (finished_run / name).read_text()
    original = json.loads((finished_run / "checkpoint.json").read_text())
    kept = json.loads(files["checkpoint.json"])
    assert "population" in original["ga"] and "population" not in kept["ga"]
    original["ga"].pop("population")
    assert kept == original   # config, fingerprint, lineage, history: all as saved
    assert path.stat().st_size < (finished_run / "checkpoint.json").stat().st_size


def test_a_restored_run_is_finished_for_evodyn_and_for_the_reproduction(finished_run, tmp_path):
    path = tmp_path / "results" / "f1-seed5.json.xz"
    archive.save(finished_run, path)
    restored = tmp_path / "runs" / "f1-seed5"
    archive.restore(path, restored)
    resumed = subprocess.run([CLI, "evolve", "--resume", str(restored), "--quiet"], cwd=SOURCE,
                             capture_output=True, text=True)
    assert resumed.returncode == 0, resumed.stderr
    assert json.loads((restored / "result.json").read_text()) == json.loads((finished_run / "result.json").read_text())
    score = subprocess.run([CLI, "score", "--genome", str(restored / "best.json"), "--draws", "2", "--json"],
                           cwd=SOURCE, capture_output=True, text=True)
    assert score.returncode == 0, score.stderr


def spec_of(folder):
    """A plan entry whose run is `folder`'s: the reproduction's view of it."""
    experiment = plan.Experiment(folder.name.removesuffix("-seed5"), "configs/dejong_f1.toml", "chemotaxis",
                                 {"smoke": 1})
    return plan.RunSpec(experiment, 5, tuple(OPTIONS[5::2]))


def test_the_reproduction_restores_a_missing_folder_and_archives_a_result_only_once(finished_run, tmp_path):
    evodyn = Evodyn(CLI, SOURCE)
    spec = spec_of(finished_run)
    source = RunFolders(evodyn, finished_run.parent, 1, tmp_path / "results")
    assert source.bring_up_to_date(spec) == "reused"
    archived = source.archive(spec)
    written = archived.stat().st_mtime_ns
    source.bring_up_to_date(spec)
    assert archived.stat().st_mtime_ns == written   # the same result is not archived again

    clone = RunFolders(evodyn, tmp_path / "clone-runs", 1, tmp_path / "results")
    assert clone.state(spec) == "finished"
    assert clone.bring_up_to_date(spec) == "reused"
    assert (clone.folder(spec) / "result.json").read_text() == (finished_run / "result.json").read_text()


@pytest.mark.parametrize("damage", ["truncated", "not xz", "another format", "a file missing"])
def test_a_damaged_archive_is_named_in_one_line(finished_run, tmp_path, damage):
    path = tmp_path / "f1-seed5.json.xz"
    archive.save(finished_run, path)
    data = path.read_bytes()
    document = json.loads(lzma.decompress(data))
    if damage == "truncated":
        path.write_bytes(data[: len(data) // 2])
    elif damage == "not xz":
        path.write_text("{}")
    elif damage == "another format":
        path.write_bytes(lzma.compress(json.dumps({**document, "format": "zip"}).encode()))
    else:
        del document["files"]["log.csv"]
        path.write_bytes(lzma.compress(json.dumps(document).encode()))
    with pytest.raises(archive.ArchiveError) as error:
        archive.restore(path, tmp_path / "restored")
    assert str(path) in str(error.value) and "\n" not in str(error.value)
    assert not (tmp_path / "restored").exists()   # nothing half-restored


def test_a_damaged_archive_makes_the_run_start_again_rather_than_stop_the_plan(finished_run, tmp_path, capsys):
    spec = spec_of(finished_run)
    folders = RunFolders(Evodyn(CLI, SOURCE), tmp_path / "runs", 1, tmp_path / "results")
    folders.archive(spec).parent.mkdir(parents=True)
    folders.archive(spec).write_text("damaged")
    assert folders.state(spec) == "absent"
    assert "not a readable run archive" in capsys.readouterr().err
