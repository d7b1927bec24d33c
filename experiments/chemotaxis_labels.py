#!/usr/bin/env python3
"""Checks the chemotaxis behaviour classifiers against labels given by eye to replayed trials.

`evodyn analyze behavior` sorts each trial's path near the patch (stop, small circle, orbit, patrol,
irregular) and its approach far from it (klinotaxis, tropotaxis, other) by numeric rules
(include/evodyn/analysis/chemotaxis_behavior.hpp). Tests pin each rule's boundaries on drawn
paths; this checks the rules against what a person sees in real replays.

    python3 experiments/chemotaxis_labels.py sheets [--labels FILE]   # draws the trials, without the classifier's verdicts
    (label each trial by eye in FILE)
    python3 experiments/chemotaxis_labels.py compare [--labels FILE]  # the classifier against the labels

FILE (default docs/labels/chemotaxis_trials.csv) lists each agent's genome once per trial to label.
`sheets` plays that many random starts (seed SEED, twice the agent's T, as the analysis plays them)
of each agent and draws, per trial, the whole path and a view of 70 px around the patch, numbered,
into runs/chemotaxis-labels/<FILE's name>/sheet-K.png. The labeller sees nothing the classifier
computes. `compare` runs `evodyn analyze behavior` on the same starts and writes the agreement,
label by label, to agreement.md beside the sheets.
"""
import argparse
import csv
import json
import sys
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from reproduction import figures, measures  # noqa: E402
from reproduction.report import write_atomically  # noqa: E402
from reproduction.runs import Evodyn  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
LABELS = REPO / "docs/labels/chemotaxis_trials.csv"
SEED, ZOOM, PER_SHEET = 4000, 70, 6


def read_labels(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def trials_of(rows):
    """Each agent, in the file's order, with its number of trials to label."""
    return Counter(r["agent"] for r in rows)


def replay_duration(agent):
    """Twice the agent's own T, as `evodyn analyze behavior` plays it."""
    return 2 * json.loads((REPO / agent).read_text())["config"]["task.duration"]


def sheets(evodyn, rows, out_dir):
    half = measures.model_numeric(REPO, "chemotaxis.xml", "arena_half_width")
    patch = measures.model_numeric(REPO, "chemotaxis.xml", "patch_radius")
    panels, number = [], 0
    for agent, count in trials_of(rows).items():
        out = out_dir / "replays" / agent.replace("/", "_")
        trials = measures.chemotaxis_replay(evodyn, REPO / agent, out, random_starts=count,
                                            duration=replay_duration(agent), seed=SEED)
        for k in sorted(trials):
            number += 1
            panels.append(figures.path_panel(f"{number}: {agent} trial {k}", [trials[k]], half, patch))
            panels.append(figures.path_panel(f"{number}: near the patch", [trials[k]], half, patch, zoom=ZOOM))
    per = 2 * PER_SHEET
    for s in range(0, len(panels), per):
        figures.save(out_dir / f"sheet-{s // per + 1}.png", panels[s:s + per], columns=4, width=1600, row_height=400)
    print(f"{number} trials drawn in {out_dir}/sheet-*.png")


def switches(far, near):
    """Claim 3's pattern: klinotaxis far from the patch, tropotaxis near it."""
    return "yes" if (far, near) == ("klinotaxis", "tropotaxis") else "no"


def classified(trial):
    """The classifier's calls on one trial, by label column."""
    far, near = trial["approach"]["far"]["class"], trial["approach"]["near"]["class"]
    return {"near_patch": trial["near_patch"]["class"], "far_approach": far, "near_approach": near,
            "switch": switches(far, near)}


def labelled(row):
    """The labeller's calls on one trial; the switch where both approaches are labelled."""
    calls = {field: row.get(field) or "" for field in ("near_patch", "far_approach", "near_approach")}
    both = calls["far_approach"] and calls["near_approach"]
    calls["switch"] = switches(calls["far_approach"], calls["near_approach"]) if both else ""
    return calls


def compare(evodyn, rows, out_dir):
    verdicts = {}
    for agent, count in trials_of(rows).items():
        b = evodyn.json("analyze", "behavior", "--genome", REPO / agent, "--starts", count, "--seed", SEED)
        for k, t in enumerate(b["trials"]):
            verdicts[(agent, k)] = classified(t)
    lines = []
    for field in ("near_patch", "far_approach", "near_approach", "switch"):
        calls = [(r, labelled(r)[field], verdicts[(r["agent"], int(r["trial"]))][field]) for r in rows]
        calls = [(r, eye, rule) for r, eye, rule in calls if eye]
        if not calls:
            continue
        title = "klinotaxis far, tropotaxis near (claim 3)" if field == "switch" else field.replace("_", " ")
        agree = sum(eye == rule for _, eye, rule in calls)
        lines += [f"## {title}: the classifier agrees on {agree} of {len(calls)} trials", "",
                  "| label by eye | classifier | trials |", "|---|---|---|"]
        lines += [f"| {a} | {b} | {n} |" for (a, b), n in sorted(Counter((e, c) for _, e, c in calls).items())]
        disagreements = [f"{r['agent']} trial {r['trial']} ({eye} by eye, {rule} by the classifier)"
                         for r, eye, rule in calls if eye != rule]
        lines += ["", "Disagreements: " + ("; ".join(disagreements) if disagreements else "none") + ".", ""]
    write_atomically(out_dir / "agreement.md", "\n".join(lines))
    print("\n".join(lines))


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("mode", choices=["sheets", "compare"])
    p.add_argument("--labels", type=Path, default=LABELS, help="the trials to label (default: %(default)s)")
    p.add_argument("--evodyn", default="build/bin/evodyn")
    a = p.parse_args()
    out_dir = REPO / "runs/chemotaxis-labels" / a.labels.stem
    out_dir.mkdir(parents=True, exist_ok=True)
    (sheets if a.mode == "sheets" else compare)(Evodyn(a.evodyn, REPO), read_labels(a.labels), out_dir)


if __name__ == "__main__":
    main()
