"""The whole reproduction pipeline at smoke scale (one tiny run per experiment), into a scratch
folder: every run evolves, every claim is assessed without an analysis failing, and the report
shows every figure it names; the runs' archives alone give the same findings; a stopped
reproduction stops its run at a checkpoint and resumes it. A paper-scale report takes hours to
reach its claims; a bug in one would otherwise show only then.

ctest sets EVODYN_BINARY and EVODYN_SOURCE_DIR."""
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("EVODYN_SOURCE_DIR", Path(__file__).resolve().parents[2]))
CLI = os.environ.get("EVODYN_BINARY", str(SOURCE / "build" / "bin" / "evodyn"))
sys.path.insert(0, str(SOURCE / "experiments"))

from reproduce import CLAIMS  # noqa: E402
from reproduction import plan  # noqa: E402


def reproduce_smoke(out):
    done = subprocess.run([sys.executable, str(SOURCE / "experiments" / "reproduce.py"), "--scale", "smoke",
                           "--evodyn", CLI, "--out", str(out)], cwd=SOURCE, capture_output=True, text=True)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    assert "Traceback" not in done.stderr
    return done.stdout


def verdicts(report):
    return re.findall(r"^\*\*Verdict: (.+?)\.\*\*", report, re.MULTILINE)


def findings(report):
    """Each claim's measured numbers and verdict."""
    return re.findall(r"^\*\*Measured\.\*\*$(.*?)^\*\*Verdict: .+?\*\*", report, re.MULTILINE | re.DOTALL)


@pytest.fixture(scope="module")
def smoke(tmp_path_factory):
    out = tmp_path_factory.mktemp("smoke")
    return out, reproduce_smoke(out)


def test_every_claim_is_assessed_from_runs_made_from_scratch(smoke):
    out, stdout = smoke
    assert stdout.count(": started (") == len(plan.EXPERIMENTS)   # nothing reused from the repository
    report = (out / "docs" / "REPRODUCTION-smoke.md").read_text()
    assert len(verdicts(report)) == len(CLAIMS)
    assert set(verdicts(report)) <= {"reproduced", "partly", "not reproduced"}   # none "not assessed" or "not run"
    figures = re.findall(r"!\[[^]]*\]\((figures/smoke/[^)]+)\)", report)
    assert figures
    for figure in figures:
        assert (out / "docs" / figure).stat().st_size > 1000, figure
    assert "Every planned run finished." in report
    assert not (SOURCE / "docs" / "REPRODUCTION-smoke.md").exists()


def test_a_clone_without_run_folders_reports_the_same_from_the_archived_runs(smoke):
    out, _ = smoke
    report = (out / "docs" / "REPRODUCTION-smoke.md").read_text()
    archives = sorted((out / "experiments" / "results" / "smoke").glob("*.json.xz"))
    assert len(archives) == len(plan.EXPERIMENTS)
    shutil.rmtree(out / "experiments" / "runs")
    again = reproduce_smoke(out)
    assert ": started (" not in again and again.count(": reused (") == len(plan.EXPERIMENTS)
    restored = (out / "docs" / "REPRODUCTION-smoke.md").read_text()
    assert verdicts(restored) == verdicts(report)
    assert findings(restored) == findings(report) and len(findings(report)) == len(CLAIMS)


def evodyn_processes_writing_to(folder):
    """PIDs of evodyn processes whose command line names `folder`."""
    found = []
    for proc in Path("/proc").iterdir():
        try:
            command = (proc / "cmdline").read_bytes().split(b"\0")
        except OSError:
            continue
        if command and command[0].endswith(b"evodyn") and any(str(folder).encode() in part for part in command):
            found.append(int(proc.name))
    return found


def test_a_stopped_reproduction_stops_its_run_at_a_checkpoint_and_resumes_it(tmp_path):
    reproduce = [sys.executable, str(SOURCE / "experiments" / "reproduce.py"), "--scale", "smoke", "--only",
                 "walker_reflexive", "--evodyn", CLI, "--out", str(tmp_path)]
    run_dir = tmp_path / "experiments" / "runs" / "smoke" / "walker_reflexive-seed1"
    process = subprocess.Popen(reproduce, cwd=SOURCE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while not (run_dir / "checkpoint.json").exists() and time.monotonic() < deadline:
        time.sleep(0.02)
    process.send_signal(signal.SIGTERM)   # to reproduce.py alone, as `kill PID` does
    _, stderr = process.communicate(timeout=120)
    assert process.returncode != 0
    assert "stopped by signal 15; the same command resumes the runs" in stderr
    assert evodyn_processes_writing_to(tmp_path) == []   # the run did not go on by itself
    assert "evodyn: stopped by SIGTERM" in (run_dir.parent / "walker_reflexive-seed1.log").read_text()
    assert not (run_dir / "result.json").exists()

    again = subprocess.run(reproduce, cwd=SOURCE, capture_output=True, text=True)
    assert again.returncode == 0, again.stderr[-2000:]
    assert "walker_reflexive-seed1: resumed" in again.stdout
    assert (run_dir / "result.json").exists()
