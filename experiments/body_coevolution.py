#!/usr/bin/env python3
"""Does evolving the body with its controller find the tripod more often than a fixed body?

Evolves the quick hexapod twice per seed, on the shipped insect (configs/walker_quick.toml) and with
leg length, hip spacing and hip range as body genes (configs/walker_body_genes.toml), at the same
population and trial budget; walks each run's chosen genome WALKS times from fresh starts
(`evodyn analyze gait --walks`), and writes a table, the verdict and figures: the body genes of
every generation's best (lineage.csv), and speed against stable tripods per run.

    python3 experiments/body_coevolution.py [--seeds 1 2 3 4 5] [--population 500] [--trials 40000]
        [--out runs/coevolution] [--figures docs/figures] [--evodyn build/bin/evodyn]

The rule, fixed before seeds 2-5 were run (seed 1 had been seen): a run is a stable tripod when at
least half of its walks are tripods without a fall (the acceptance rule of docs/ACCEPTANCE.md);
co-evolution finds the tripod more often when more of its seeds are stable tripods than of the
fixed body's, and the report gives Fisher's exact p for the two counts beside it.
Resumable: finished runs are reused, interrupted ones resumed.
"""
import argparse
import csv
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from reproduction.claims import fisher_exact_p  # noqa: E402
from reproduction.plan import Experiment, RunSpec  # noqa: E402
from reproduction.report import write_atomically  # noqa: E402
from reproduction.runs import Evodyn, RunFolders  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
ARMS = {"fixed": "configs/walker_quick.toml", "genes": "configs/walker_body_genes.toml"}
GENES = ("body.leg_length", "body.hip_spacing", "body.hip_range")
SHIPPED = {"body.leg_length": 15.0, "body.hip_spacing": 12.5, "body.hip_range": 0.5236}


def arguments():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4, 5])
    p.add_argument("--population", type=int, default=500)
    p.add_argument("--trials", type=int, default=40000)
    p.add_argument("--walks", type=int, default=20)
    p.add_argument("--walk", type=float, default=220.0, help="time units per walk")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--out", default="runs/coevolution")
    p.add_argument("--figures", default="docs/figures")
    p.add_argument("--evodyn", default="build/bin/evodyn")
    return p.parse_args()


def lineage_genes(folder):
    with open(folder / "lineage.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    return [int(r["generation"]) for r in rows], {g: [float(r[g]) for r in rows] for g in GENES}


def measure(evodyn, folder, a):
    gait = evodyn.json("analyze", "gait", "--genome", folder / "best.json", "--walks", a.walks,
                       "--duration", a.walk)
    best = json.loads((folder / "best.json").read_text())
    genes = {n: v for n, v in zip(best["parameter_names"], best["parameters"]) if n in GENES}
    walks = gait["walks"]
    return {"stable_tripods": walks["stable_tripod"], "in_phase": walks["in_phase"],
            "without_falls": walks["without_falls"], "speed": walks["speed"]["mean"],
            "error": best["rescored"]["mean"], "genes": genes,
            "stable": 2 * walks["stable_tripod"] >= walks["count"]}


def gene_figure(path, lineages):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(GENES), figsize=(13, 3.8))
    for axis, gene in zip(axes, GENES):
        for seed, (generations, genes) in sorted(lineages.items()):
            axis.plot(generations, genes[gene], label=f"seed {seed}", lw=1.2)
        axis.axhline(SHIPPED[gene], color="black", ls="--", lw=0.8, label="shipped insect")
        axis.set_title(gene)
        axis.set_xlabel("generation")
    axes[0].set_ylabel("value in the generation's best")
    axes[-1].legend(fontsize=8)
    fig.suptitle("Body genes of each generation's best genome")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def outcome_figure(path, results, walks):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axis = plt.subplots(figsize=(6, 4.2))
    for arm, marker, colour in (("fixed", "o", "#7f7f7f"), ("genes", "s", "#2ca02c")):
        runs = [r for (a, _), r in results.items() if a == arm]
        axis.scatter([r["stable_tripods"] for r in runs], [r["speed"] for r in runs], marker=marker,
                     color=colour, label={"fixed": "shipped body", "genes": "body genes"}[arm], s=50)
    axis.set_xlabel(f"stable tripods in {walks} walks")
    axis.set_ylabel("mean speed")
    axis.set_xlim(-1, walks + 1)
    axis.legend()
    axis.set_title("Evolved walkers: gait and speed per run")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def table(results, seeds):
    lines = ["| seed | body | stable tripods | in phase | no falls | speed | re-scored error | leg length | hip spacing | hip range |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for seed in seeds:
        for arm in ARMS:
            r = results[(arm, seed)]
            genes = [f"{r['genes'][g]:.3g}" if g in r["genes"] else "shipped" for g in GENES]
            lines.append(f"| {seed} | {arm} | {r['stable_tripods']} | {r['in_phase']} | {r['without_falls']} | "
                         f"{r['speed']:.2f} | {r['error']:.0f} | " + " | ".join(genes) + " |")
    return "\n".join(lines)


def main():
    a = arguments()
    evodyn = Evodyn(a.evodyn, REPO)
    folders = RunFolders(evodyn, REPO / a.out, a.threads)
    results, lineages = {}, {}
    for seed in a.seeds:
        for arm, config in ARMS.items():
            spec = RunSpec(Experiment(f"coevolution-{arm}", config, "walker", {}), seed,
                           (f"ga.population_size={a.population}", f"ga.total_trials={a.trials}"))
            done = folders.bring_up_to_date(spec)
            folder = folders.folder(spec)
            results[(arm, seed)] = measure(evodyn, folder, a)
            if arm == "genes":
                lineages[seed] = lineage_genes(folder)
            r = results[(arm, seed)]
            print(f"seed {seed} {arm:5s} ({done}): stable tripods {r['stable_tripods']}/{a.walks}, "
                  f"speed {r['speed']:.2f}", flush=True)
    n = len(a.seeds)
    counts = {arm: sum(results[(arm, s)]["stable"] for s in a.seeds) for arm in ARMS}
    p = fisher_exact_p(counts["genes"], n, counts["fixed"], n)
    verdict = "yes" if counts["genes"] > counts["fixed"] else "no"
    report = (f"{table(results, a.seeds)}\n\nStable tripods (at least half of {a.walks} walks): body genes "
              f"{counts['genes']} of {n}, shipped body {counts['fixed']} of {n} (Fisher's exact p = {p:.3g}). "
              f"Co-evolution finds the tripod more often: {verdict}.\n")
    out = REPO / a.out
    write_atomically(out / "table.md", report)
    figures = REPO / a.figures
    figures.mkdir(parents=True, exist_ok=True)
    gene_figure(figures / "coevolution_genes.png", lineages)
    outcome_figure(figures / "coevolution_outcomes.png", results, a.walks)
    print("\n" + report)
    print(f"table: {out / 'table.md'}; figures: {figures}/coevolution_genes.png, coevolution_outcomes.png")


if __name__ == "__main__":
    main()
