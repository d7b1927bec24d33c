"""docs/REPRODUCTION*.md: each claim with the paper's words, the rule, our numbers, figures and the verdict."""
import os
import tempfile
from collections import Counter
from pathlib import Path

from . import plan
from .claims import NOT, NOT_RUN, PARTLY, REPRODUCED, counted, number, table

SCALE_TEXT = {
    "quick": "**Quick scale**: budgets far below the paper's (see the table), a smoke test of the whole "
             "pipeline and a first look at the trends; verdicts at this scale say little about the paper.",
    "paper": "**Paper scale**: the Appendix budgets and the paper's run counts.",
    "smoke": "**Smoke scale**: one tiny run per experiment, a check of the pipeline only; its verdicts mean nothing.",
}


def write_atomically(path, text):
    """Writes text (or bytes) to `path` whole or not at all."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, temporary = tempfile.mkstemp(dir=path.parent, suffix=".tmp")
    with os.fdopen(fd, "wb" if isinstance(text, bytes) else "w") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.chmod(temporary, 0o644)
    os.replace(temporary, path)


def budget_lines(scale):
    rows = []
    for family, b in plan.BUDGETS[scale].items():
        keep = "Appendix"
        rows.append((family, b.population_size or keep, b.total_trials or keep, b.mutation_rate or "config's",
                     b.rescore_draws or "config's (100)"))
    return table(["task", "population", "trials per run", "mutation rate", "re-scoring draws"], rows)


def run_lines(study):
    rows = []
    for e in plan.EXPERIMENTS:
        runs = study.runs(e.name)
        for r in runs:
            res = r.result
            rows.append((r.name, number(res["selected"]), f"{number(res['rescored'])} ± {number(res['rescored_std'])}",
                         res["generations"], res["trials"], f"{res['seconds']:.0f}"))
    return table(["run", "best (selected draw)", "best re-scored (± sd)", "generations", "trials", "seconds"], rows)


def missing_lines(study):
    lines = []
    for e in plan.EXPERIMENTS:
        have, want = len(study.runs(e.name)), study.planned[e.name]
        if have < want:
            lines.append(f"- {e.name}: {have} of {want} runs finished at this scale ({e.config}).")
    return lines or ["Every planned run finished."]


VERDICT_RANK = {NOT: 0, PARTLY: 1, REPRODUCED: 2}


def literal_lines(assessed):
    """Where a claim judged again under the literal model fares better than under the chosen one."""
    number_of = {c.title: (k + 1, f) for k, (c, f) in enumerate(assessed)}
    pairs = [(number_of[c.twin_of], (k + 1, f)) for k, (c, f) in enumerate(assessed) if c.twin_of]
    judged = [(chosen, literal) for chosen, literal in pairs
              if chosen[1].verdict in VERDICT_RANK and literal[1].verdict in VERDICT_RANK]
    if not judged:
        return []
    better = [f"claim {lk} ({lf.verdict}) against claim {ck} ({cf.verdict})" for (ck, cf), (lk, lf) in judged
              if VERDICT_RANK[lf.verdict] > VERDICT_RANK[cf.verdict]]
    text = ("**The literal chemotaxis model fares better than the chosen one** on " + "; ".join(better) + "."
            if better else f"The literal chemotaxis model fares no better than the chosen one on any of the "
                           f"{len(judged)} claims judged under both.")
    return [text, ""]


# docs/PERFORMANCE.md, "Evaluation across MPI ranks": a run as 2 ranks x 1 thread took 0.97x its time with
# 2 threads (measured), and its model of many machines (not measured) gives 85% efficiency at 64 cores.
MPI_SAME_CORES = 0.97
MPI_MODEL_CORES, MPI_MODEL_EFFICIENCY = 64, 0.85


def time_lines(runs):
    """How long the evolutions take: their sum on this machine, and with the Open MPI evaluator."""
    seconds = sum(r.result["seconds"] for r in runs)
    workers = sorted({r.result["threads"] for r in runs})  # result.json's "threads" counts every rank's
    core_seconds = sum(r.result["seconds"] * r.result["threads"] for r in runs)
    modelled = core_seconds / (MPI_MODEL_CORES * MPI_MODEL_EFFICIENCY)
    return [f"**How long it takes**: the evolutions of the finished runs took {seconds / 3600:.1f} h of wall time, "
            f"one run at a time, each on {' or '.join(map(str, workers))} workers (threads, or MPI ranks x threads; "
            f"analysis and figures not included; a run that shared its cores with other jobs took longer than on an idle machine). With "
            f"the Open MPI evaluator on the same cores (ranks x 1 thread) a run measured {MPI_SAME_CORES}x its "
            f"threaded time, so about {seconds * MPI_SAME_CORES / 3600:.1f} h; over {MPI_MODEL_CORES} cores of "
            f"several machines (`--launcher \"mpirun -n {MPI_MODEL_CORES} ...\"`) the model of docs/PERFORMANCE.md, "
            f"not a measurement, puts it at about {modelled / 60:.0f} min.", ""]


def build_lines(runs, commit):
    """Which evodyn builds evolved the runs, when not only the report's own commit."""
    builds = Counter(r.result["build"] for r in runs)
    if not builds or set(builds) == {commit}:
        return []
    made = ", ".join(f"{build} ({counted(n, 'run')})" for build, n in sorted(builds.items()))
    return [f"**Builds**: the runs were evolved by evodyn {made}, as each run's result.json records (\"-dirty\": "
            f"built from a working tree with uncommitted changes); a finished run is reused only while its config and "
            f"the fingerprint of the files it read are what the command's evodyn would run.", ""]


def render(study, assessed, commit, command, wall_seconds):
    scale = study.scale
    out = [f"# Reproduction of Beer & Gallagher (1992): {scale} scale", "",
           f"Written by `{command}` from evodyn commit {commit}; do not edit by hand, re-run the command.", "",
           SCALE_TEXT[scale], ""]
    runs = [r for e in plan.EXPERIMENTS for r in study.runs(e.name)]
    out += build_lines(runs, commit)
    out += time_lines(runs)
    out += ["Errors are the tasks' mean errors (lower is better): chemotaxis, the squared final distance to the patch "
            "centre in px^2; locomotion, (max speed x duration - distance)^2. Every run reports two bests: the "
            "*selected* one is the single noisy draw that made that genome the best of its population (it flatters "
            "itself); the *re-scored* one is that genome's mean over fresh draws (random neuron states and starts). "
            "Verdicts are computed from the numbers by the stated rules.", ""]
    out += literal_lines(assessed)
    counts = Counter(f.verdict for _, f in assessed)
    out += ["## Summary", "", ", ".join(f"{v}: {n}" for v, n in counts.items()) + ".", ""]
    out += table(["#", "claim", "verdict"], [(k + 1, c.title, f.verdict) for k, (c, f) in enumerate(assessed)])
    out += ["", "## Budgets and runs", ""] + budget_lines(scale)
    evolution_seconds = sum(r.result["seconds"] for r in runs)
    out += ["", f"Runs: seeds 1..n per experiment; run folders under experiments/runs/{scale}/, restored from their "
                f"archives in experiments/results/{scale}/ where a clone has no folder. The runs' own "
                f"times (below) sum to {evolution_seconds:.0f} s; this invocation took {wall_seconds:.0f} s of "
                "wall time (runs reused from earlier invocations cost nothing in it).", ""]
    out += run_lines(study) + ["", "Not run (or not finished) at this scale:", ""] + missing_lines(study)
    section = None
    for k, (claim, finding) in enumerate(assessed):
        if claim.section != section:
            section = claim.section
            out += ["", f"## Section {section}"]
        out += ["", f"### {k + 1}. {claim.title}", "", f"> {claim.quote}", "", f"**Rule.** {claim.rule}", ""]
        if finding.verdict != NOT_RUN:
            out += ["**Measured.**", ""] + finding.numbers + [""]
            out += [f"![{name}](figures/{scale}/{name})" for name in finding.figures]
            out += [""] if finding.figures else []
        out += [f"**Verdict: {finding.verdict}.** {finding.why}"]
    return "\n".join(out) + "\n"
