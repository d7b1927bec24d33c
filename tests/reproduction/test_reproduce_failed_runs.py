"""When runs fail, experiments/reproduce.py keeps the report and figures it finds instead of
replacing them with one that judges the claims "not run", and says so in its exit message."""
import os
import subprocess
import sys
from pathlib import Path

SOURCE = Path(os.environ.get("EVODYN_SOURCE_DIR", Path(__file__).resolve().parents[2]))


def broken_evodyn(folder):
    binary = folder / "evodyn"
    binary.write_text("#!/bin/sh\necho 'evodyn: broken on purpose' >&2\nexit 1\n")
    binary.chmod(0o755)
    return binary


def test_failed_runs_leave_the_report_and_figures_as_they_were(tmp_path):
    report = tmp_path / "docs" / "REPRODUCTION-quick.md"
    figure = tmp_path / "docs" / "figures" / "quick" / "fig_trajectories.png"
    figure.parent.mkdir(parents=True)
    report.write_text("the report of the runs that worked\n")
    figure.write_bytes(b"a figure of the runs that worked")
    done = subprocess.run([sys.executable, str(SOURCE / "experiments" / "reproduce.py"), "--scale", "quick",
                           "--only", "leg_reflexive", "--evodyn", str(broken_evodyn(tmp_path)),
                           "--out", str(tmp_path)], capture_output=True, text=True)
    assert done.returncode != 0
    last = done.stderr.strip().splitlines()[-1]
    assert "2 runs failed: leg_reflexive-seed1, leg_reflexive-seed2" in last
    assert "not rewritten" in last
    assert report.read_text() == "the report of the runs that worked\n"
    assert figure.read_bytes() == b"a figure of the runs that worked"
