"""The whole reproduction pipeline at smoke scale (one tiny run per experiment), into a scratch
folder: every run evolves, every claim is assessed without an analysis failing, and the report
shows every figure it names. A paper-scale report takes hours to reach its claims; a bug in one
would otherwise show only then.

ctest sets EVODYN_BINARY and EVODYN_SOURCE_DIR."""
import os
import re
import subprocess
import sys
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
