#!/usr/bin/env python3
"""Does evolving the body with its controller find the tripod more often than a fixed body?

Evolves a hexapod config twice per seed, on the shipped insect and with leg length, hip spacing and
hip range as body genes (the ranges of configs/walker_body_genes.toml), at the same population and
trial budget; walks each run's chosen genome WALKS times from fresh starts
(`evodyn analyze gait --walks`), and writes a table, the verdict and figures: the body genes of
every generation's best (lineage.csv), speed against stable tripods per run, and a filmstrip of each
co-evolved walker on its body.

    python3 experiments/body_coevolution.py [--config configs/walker_quick.toml] [--seeds 1 2 3 4 5]
        [--population 500] [--trials 40000] [--arms fixed genes evolved] [--out runs/coevolution]
        [--figures docs/figures]

The Appendix budget: --config configs/walker_reflexive.toml --trials 100000 --out runs/coevolution-appendix.
Other gene ranges: --range hip_spacing=[8,24] --out runs/coevolution-wide.
Figures are named after the --out folder (coevolution_genes.png, coevolution_outcomes.png).

The rule, fixed before seeds 2-5 were run (seed 1 had been seen): a run is a stable tripod when at
least half of its walks are tripods without a fall (the acceptance rule of docs/ACCEPTANCE.md);
co-evolution finds the tripod more often when more of its seeds are stable tripods than of the
fixed body's, and the report gives Fisher's exact p for the two counts beside it.
Resumable: finished runs are reused, interrupted ones resumed.
"""
import argparse
import json
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from reproduction.claims import fisher_exact_p  # noqa: E402
from reproduction.coevolution import chosen_genes, evolve_arms, gene_figure, lineage_genes, outcome_figure, table  # noqa: E402
from reproduction.plan import Experiment, RunSpec  # noqa: E402
from reproduction.report import write_atomically  # noqa: E402
from reproduction.runs import Evodyn, RunFolders  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
# fixed: the config's body; genes: the body co-evolved; evolved: a controller evolved from scratch on
# the body the genes run of the same seed ended with, held fixed (is it the body or the co-evolution?).
ARMS = ("fixed", "genes", "evolved")
ARM_LOOKS = {"fixed": ("o", "#7f7f7f", "shipped body"), "genes": ("s", "#2ca02c", "body genes"),
             "evolved": ("^", "#1f77b4", "co-evolved body, fixed")}
GENE_RANGES = {"leg_length": "[10.0,20.0]", "hip_spacing": "[8.0,16.0]", "hip_range": "[0.3,0.7]"}
SHIPPED = {"body.leg_length": 15.0, "body.hip_spacing": 12.5, "body.hip_range": 0.5236}
COLUMNS = [("stable tripods", lambda r: str(r["stable_tripods"])), ("in phase", lambda r: str(r["in_phase"])),
           ("no falls", lambda r: str(r["without_falls"])), ("speed", lambda r: f"{r['speed']:.2f}"),
           ("re-scored error", lambda r: f"{r['error']:.0f}")]


def arguments():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--config", default="configs/walker_quick.toml", help="the hexapod experiment of both arms")
    p.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4, 5])
    p.add_argument("--range", action="append", default=[], metavar="FEATURE=[LO,HI]",
                   help=f"another range for a gene ({', '.join(GENE_RANGES)}), e.g. hip_spacing=[8,24]")
    p.add_argument("--population", type=int, default=500)
    p.add_argument("--trials", type=int, default=40000)
    p.add_argument("--walks", type=int, default=20)
    p.add_argument("--walk", type=float, default=220.0, help="time units per walk")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--arms", nargs="+", choices=ARMS, default=list(ARMS),
                   help="which arms to run (fixed and genes make the verdict; evolved needs genes)")
    p.add_argument("--out", default="runs/coevolution")
    p.add_argument("--figures", default="docs/figures")
    p.add_argument("--evodyn", default="build/bin/evodyn")
    a = p.parse_args()
    if not {"fixed", "genes"} <= set(a.arms):
        p.error("--arms must include fixed and genes: the verdict compares them")
    a.arms = [arm for arm in ARMS if arm in a.arms]
    a.ranges = dict(GENE_RANGES)
    for assignment in a.range:
        feature, _, bounds = assignment.partition("=")
        if feature not in GENE_RANGES or not bounds:
            p.error(f"--range {assignment}: expected FEATURE=[LO,HI] with FEATURE one of {', '.join(GENE_RANGES)}")
        a.ranges[feature] = bounds
    return a


def measure(evodyn, folder, a):
    gait = evodyn.json("analyze", "gait", "--genome", folder / "best.json", "--walks", a.walks,
                       "--duration", a.walk)
    best = json.loads((folder / "best.json").read_text())
    walks = gait["walks"]
    return {"stable_tripods": walks["stable_tripod"], "in_phase": walks["in_phase"],
            "without_falls": walks["without_falls"], "speed": walks["speed"]["mean"],
            "error": best["rescored"]["mean"], "genes": chosen_genes(folder, SHIPPED),
            "stable": 2 * walks["stable_tripod"] >= walks["count"]}


def film(evodyn, folder, path):
    """A filmstrip of the evolved walker on its evolved body: 20 time units, 8 frames."""
    scratch = folder / "film"
    evodyn("render", "--genome", folder / "best.json", "--out", scratch, "--duration", 20, "--fps", 10,
           "--frames-every", 0, "--no-video", "--width", 480, "--height", 320)
    (scratch / "filmstrip.png").replace(path)


def main():
    a = arguments()
    evodyn = Evodyn(a.evodyn, REPO)
    folders = RunFolders(evodyn, REPO / a.out, a.threads)
    results, lineages = {}, {}
    prefix = Path(a.out).name
    figures = REPO / a.figures
    figures.mkdir(parents=True, exist_ok=True)
    budget = (f"ga.population_size={a.population}", f"ga.total_trials={a.trials}")
    genes = tuple(f"body.genes.{feature}={bounds}" for feature, bounds in a.ranges.items())
    out = REPO / a.out

    def evolved_body(seed):
        return out / f"evolved-body-seed{seed}.xml"

    def spec_of(arm, seed):
        assignments = {"fixed": budget, "genes": budget + genes,
                       "evolved": budget + (f"task.model={os.path.relpath(evolved_body(seed), REPO)}",)}[arm]
        return RunSpec(Experiment(f"coevolution-{arm}", a.config, "walker", {}), seed, assignments)

    for seed, arm, folder, done in evolve_arms(folders, a.seeds, a.arms, spec_of):
        results[(arm, seed)] = measure(evodyn, folder, a)
        if arm == "genes":
            lineages[seed] = lineage_genes(folder, SHIPPED)
            film(evodyn, folder, figures / f"{prefix}_body_seed{seed}.png")
            evodyn("body", "--from-genome", folder / "best.json", "--out", evolved_body(seed))
        if arm == "evolved":
            results[(arm, seed)]["genes"] = results[("genes", seed)]["genes"]
        r = results[(arm, seed)]
        print(f"seed {seed} {arm:5s} ({done}): stable tripods {r['stable_tripods']}/{a.walks}, "
              f"speed {r['speed']:.2f}", flush=True)
    n = len(a.seeds)
    counts = {arm: sum(results[(arm, s)]["stable"] for s in a.seeds) for arm in a.arms}
    p = fisher_exact_p(counts["genes"], n, counts["fixed"], n)
    verdict = "yes" if counts["genes"] > counts["fixed"] else "no"
    evolved = (f" A controller evolved from scratch on the co-evolved body, held fixed: {counts['evolved']} of {n} "
               "(descriptive: this arm was added after seeds 1 and 2 of the others were seen, and is not part "
               "of the verdict)." if "evolved" in counts else "")
    report = (f"{table(results, a.seeds, a.arms, COLUMNS, SHIPPED)}\n\nStable tripods (at least half of {a.walks} walks): body genes "
              f"{counts['genes']} of {n}, shipped body {counts['fixed']} of {n} (Fisher's exact p = {p:.3g}). "
              f"Co-evolution finds the tripod more often: {verdict}.{evolved}\n")
    write_atomically(out / "table.md", report)
    gene_figure(figures / f"{prefix}_genes.png", lineages, SHIPPED, "Body genes of each generation's best genome",
                "shipped insect")
    outcome_figure(figures / f"{prefix}_outcomes.png", results, ARM_LOOKS, "stable_tripods", "speed",
                   (f"stable tripods in {a.walks} walks", "mean speed", "Evolved walkers: gait and speed per run"),
                   lambda axis: axis.set_xlim(-1, a.walks + 1))
    print("\n" + report)
    print(f"table: {out / 'table.md'}; figures: {figures}/{prefix}_genes.png, {prefix}_outcomes.png")


if __name__ == "__main__":
    main()
