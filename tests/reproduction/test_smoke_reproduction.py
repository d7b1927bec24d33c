"""The whole reproduction pipeline at smoke scale (one tiny run per experiment), into a scratch
folder: every run evolves, every claim is assessed without an analysis failing, and the report
shows every figure it names; a stopped reproduction stops its run at a checkpoint and resumes it. A paper-scale report takes hours to reach its claims; a bug in one
would otherwise show only then.

ctest sets EVODYN_BINARY and EVODYN_SOURCE_DIR."""
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

SOURCE = Path(os.environ.get("EVODYN_SOURCE_DIR", Path(__file__).resolve().parents[2]))
CLI = os.environ.get("EVODYN_BINARY", str(SOURCE / "build" / "bin" / "evodyn"))
sys.path.insert(0, str(SOURCE / "experiments"))

from reproduce import CLAIMS  # noqa: E402
from reproduction import plan  # noqa: E402


def test_every_claim_is_assessed_from_runs_made_from_scratch(tmp_path):
    done = subprocess.run([sys.executable, str(SOURCE / "experiments" / "reproduce.py"), "--scale", "smoke",
                           "--evodyn", CLI, "--out", str(tmp_path)], cwd=SOURCE, capture_output=True, text=True)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    assert done.stdout.count(": started (") == len(plan.EXPERIMENTS)   # nothing reused from the repository
    assert "Traceback" not in done.stderr

    report = (tmp_path / "docs" / "REPRODUCTION-smoke.md").read_text()
    verdicts = re.findall(r"^\*\*Verdict: (.+?)\.\*\*", report, re.MULTILINE)
    assert len(verdicts) == len(CLAIMS)
    assert set(verdicts) <= {"reproduced", "partly", "not reproduced"}   # none "not assessed" or "not run"
    figures = re.findall(r"!\[[^]]*\]\((figures/smoke/[^)]+)\)", report)
    assert figures
    for figure in figures:
        assert (tmp_path / "docs" / figure).stat().st_size > 1000, figure
    assert "Every planned run finished." in report
    assert not (SOURCE / "docs" / "REPRODUCTION-smoke.md").exists()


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
