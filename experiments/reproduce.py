#!/usr/bin/env python3
"""Reproduce Beer & Gallagher (1992) from one command: evolve every experiment of the paper (reusing
finished runs and resuming interrupted ones), analyse the evolved controllers, redraw the figures and
write docs/REPRODUCTION.md (paper scale) or docs/REPRODUCTION-<scale>.md with a verdict per claim.

    python3 experiments/reproduce.py --scale quick|paper [--only NAME ...] [--jobs 1] [--evodyn build/bin/evodyn]
    python3 experiments/reproduce.py --scale paper --status      # where the runs stand, and the time left
    python3 experiments/reproduce.py --scale paper --only 'walker*' --runs-only   # evolve some, report later

Every finished run is archived under experiments/results/<scale>/ (reproduction/archive.py): commit those
files, and a fresh clone restores the runs from them instead of evolving them again.

Python 3 standard library only; figures through gnuplot.
"""
import argparse
import fnmatch
import os
import shlex
import signal
import subprocess
import sys
import time
import traceback
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from reproduction import plan  # noqa: E402
from reproduction.claims import Finding  # noqa: E402
from reproduction.claims_chemotaxis import CLAIMS as CHEMOTAXIS  # noqa: E402
from reproduction.claims_clamp import CLAIMS as CLAMP  # noqa: E402
from reproduction.claims_evaluation import CLAIMS as EVALUATION  # noqa: E402
from reproduction.claims_literal import CLAIMS as LITERAL  # noqa: E402
from reproduction.claims_locomotion import CLAIMS as LOCOMOTION  # noqa: E402
from reproduction.claims_search import CLAIMS as SEARCH  # noqa: E402
from reproduction.report import render, write_atomically  # noqa: E402
from reproduction.runs import Evodyn, EvodynError, RunFolders, run_all, status_lines  # noqa: E402
from reproduction.study import Study  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
CLAIMS = CHEMOTAXIS + SEARCH + LOCOMOTION + CLAMP + EVALUATION + LITERAL


def arguments():
    names = [e.name for e in plan.EXPERIMENTS]
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                epilog="experiments: " + ", ".join(names))
    p.add_argument("--scale", choices=plan.SCALES, required=True)
    p.add_argument("--only", nargs="+", metavar="NAME",
                   help="run only these experiments (shell patterns, e.g. 'chemotaxis*'); the report still "
                        "covers every finished run")
    p.add_argument("--jobs", type=int, default=1, help="evolution runs at a time (threads are shared among them)")
    p.add_argument("--evodyn", default="build/bin/evodyn", help="the evodyn binary")
    p.add_argument("--out", type=Path, default=REPO, metavar="DIR",
                   help="where the runs, figures and report go, laid out as in the repository "
                        "(DIR/experiments/runs/<scale>, DIR/experiments/results/<scale>, DIR/docs/figures/<scale>, "
                        "DIR/docs/REPRODUCTION*.md); "
                        "default: the repository")
    p.add_argument("--status", action="store_true",
                   help="print which runs are finished, under way and still to start, and how long the rest should "
                        "take; run nothing")
    p.add_argument("--runs-only", action="store_true",
                   help="evolve and archive the runs, then stop: no analysis, no figures, no report (a later "
                        "invocation writes them from the archived runs)")
    p.add_argument("--launcher", default="", metavar="COMMAND",
                   help="start each evolution and scoring as one MPI job, e.g. 'mpirun -n 8 --hostfile hosts' "
                        "(--jobs of them at a time; each rank uses the threads of one run)")
    a = p.parse_args()
    if a.jobs < 1:
        p.error("--jobs must be at least 1")
    selected = names
    if a.only:
        selected = [n for n in names if any(fnmatch.fnmatch(n, pattern) for pattern in a.only)]
        unknown = [pattern for pattern in a.only if not any(fnmatch.fnmatch(n, pattern) for n in names)]
        if unknown:
            p.error(f"--only {' '.join(unknown)}: no such experiment (known: {', '.join(names)})")
    return a, selected


def commit():
    done = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=REPO, capture_output=True, text=True)
    return done.stdout.strip() or "unknown"


def assess(claims, study):
    assessed = []
    for claim in claims:
        started = time.monotonic()
        try:
            finding = claim.assess(study)
        except Exception as e:  # one failed analysis must not cost the whole report
            traceback.print_exc()
            finding = Finding("not assessed", f"the analysis failed: {e}")
        print(f"  {finding.verdict:15s} {claim.title} ({time.monotonic() - started:.0f} s)", flush=True)
        assessed.append((claim, finding))
    return assessed


def write_report(scale, evodyn, folders, runs_repo_dir, out, started):
    """Analyses every finished run, redraws the figures and writes the report."""
    figures_dir = out / "docs" / "figures" / scale
    study = Study(evodyn, folders, scale, runs_repo_dir, figures_dir, folders.runs_dir / "analysis")
    print("claims:", flush=True)
    assessed = assess(CLAIMS, study)
    for stale in figures_dir.glob("*.png"):
        if stale.name not in study.figures:
            stale.unlink()
    report = out / "docs" / ("REPRODUCTION.md" if scale == "paper" else f"REPRODUCTION-{scale}.md")
    command = f"python3 experiments/reproduce.py --scale {scale}"
    write_atomically(report, render(study, assessed, commit(), command, time.monotonic() - started))
    print(f"report: {report}; {time.monotonic() - started:.0f} s", flush=True)


def main():
    a, selected = arguments()
    started = time.monotonic()
    try:
        evodyn = Evodyn(a.evodyn, REPO, shlex.split(a.launcher))
    except EvodynError as e:
        sys.exit(f"reproduce: {e}")

    def stop(signal_number, frame):
        evodyn.stop(signal_number)
        sys.exit(f"reproduce: stopped by signal {signal_number}; the same command resumes the runs from "
                 "their checkpoints")
    for signal_number in (signal.SIGINT, signal.SIGTERM):
        signal.signal(signal_number, stop)
    out = a.out.resolve()
    # Relative to the repository (evodyn runs there) when the runs live in it, so that run configs
    # name repository paths.
    runs_dir = out / "experiments" / "runs" / a.scale
    runs_repo_dir = str(runs_dir.relative_to(REPO)) if runs_dir.is_relative_to(REPO) else str(runs_dir)
    threads = max(1, (os.cpu_count() or 1) // a.jobs)
    folders = RunFolders(evodyn, runs_dir, threads, out / "experiments" / "results" / a.scale)
    specs = plan.run_specs(a.scale, selected, runs_repo_dir)
    if a.status:
        print("\n".join(status_lines(folders, specs, a.jobs)))
        return
    print(f"{len(specs)} runs at {a.scale} scale, {a.jobs} at a time with {threads} threads each", flush=True)
    failed = run_all(folders, specs, a.jobs, lambda line: print(line, flush=True))
    if failed:
        # A report written now would judge claims as "not run" for want of runs that a broken binary
        # or config failed, and replace the good report and figures with it.
        kept = "" if a.runs_only else "; the report and figures were not rewritten (leave the failing " \
            "experiments out with --only to write them from the finished runs)"
        sys.exit(f"reproduce: {len(failed)} runs failed: {', '.join(failed)}{kept}")
    if not a.runs_only:
        write_report(a.scale, evodyn, folders, runs_repo_dir, out, started)


if __name__ == "__main__":
    main()
