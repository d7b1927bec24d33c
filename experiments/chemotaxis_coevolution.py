#!/usr/bin/env python3
"""Does evolving the chemotaxis agent's body with its network find the patch better than the fixed body?

Evolves chemotaxis twice per seed at the Appendix budget (48,000 trials, population 500): on the
shipped agent (configs/chemotaxis.toml: sensors 45 degrees either side of the midline, motors on the
rim 5 px from it) and with the sensor angle and the motor offset as body genes
(configs/chemotaxis_body_genes.toml, the same settings plus [body.genes]). Each run's chosen genome
is judged as the chemotaxis acceptance judges it: its error at T over 100 fresh draws
(`evodyn score --draws 100 --seed 1000`) and its success from 100 random starts evolution never saw
(`evodyn analyze behavior --starts 100 --seed 1000`). Writes a table, the verdict and figures: the
body genes of every generation's best (lineage.csv) and error against success per run.

    python3 experiments/chemotaxis_coevolution.py [--seeds 1 2 3 4 5] [--out runs/chemotaxis-coevolution]
        [--figures docs/figures]

The rule, fixed before any run: a run passes when its error at T is below 200 px^2 and it succeeds
from at least 90% of the random starts (the acceptance rule of docs/ACCEPTANCE.md); co-evolution
does better when more of its seeds pass than of the fixed body's, or, with equal counts, when its
median error at T is lower. Fisher's exact p for the two counts is given beside it.
Resumable: finished runs are reused, interrupted ones resumed.
"""
import argparse
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from reproduction.claims import fisher_exact_p  # noqa: E402
from reproduction.coevolution import chosen_genes, evolve_arms, gene_figure, lineage_genes, outcome_figure, table  # noqa: E402
from reproduction.plan import Experiment, RunSpec  # noqa: E402
from reproduction.report import write_atomically  # noqa: E402
from reproduction.runs import Evodyn, RunFolders  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
ARMS = {"fixed": "configs/chemotaxis.toml", "genes": "configs/chemotaxis_body_genes.toml"}
ARM_LOOKS = {"fixed": ("o", "#7f7f7f", "shipped body"), "genes": ("s", "#2ca02c", "body genes")}
SHIPPED = {"body.sensor_angle": 0.7854, "body.motor_offset": 5.0}
ERROR_BAR, SUCCESS_BAR = 200.0, 0.9
COLUMNS = [("error at T (spread)", lambda r: f"{r['error']:.1f} ({r['spread']:.1f})"),
           ("success", lambda r: f"{r['success']:.2f}"),
           ("remains at 2T", lambda r: f"{r['remains']:.2f}"),
           ("passes", lambda r: "yes" if r["passes"] else "no")]


def arguments():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4, 5])
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--out", default="runs/chemotaxis-coevolution")
    p.add_argument("--figures", default="docs/figures")
    p.add_argument("--evodyn", default="build/bin/evodyn")
    return p.parse_args()


def measure(evodyn, folder, threads):
    score = evodyn.json("score", "--genome", folder / "best.json", "--draws", 100, "--seed", 1000,
                        "--threads", threads)
    behavior = evodyn.json("analyze", "behavior", "--genome", folder / "best.json", "--starts", 100,
                           "--seed", 1000)
    r = {"error": score["mean"], "spread": score["std"], "success": behavior["success_fraction"],
         "remains": behavior["remains_fraction"], "genes": chosen_genes(folder, SHIPPED)}
    r["passes"] = r["error"] < ERROR_BAR and r["success"] >= SUCCESS_BAR
    return r


def decorate_outcomes(axis):
    axis.axhline(ERROR_BAR, color="black", ls=":", lw=0.8)
    axis.axvline(SUCCESS_BAR, color="black", ls=":", lw=0.8)
    axis.set_yscale("log")


def main():
    a = arguments()
    evodyn = Evodyn(a.evodyn, REPO)
    folders = RunFolders(evodyn, REPO / a.out, a.threads)
    figures = REPO / a.figures
    figures.mkdir(parents=True, exist_ok=True)
    prefix = Path(a.out).name
    results, lineages = {}, {}
    def spec_of(arm, seed):
        return RunSpec(Experiment(f"chemotaxis-{arm}", ARMS[arm], "chemotaxis", {}), seed)

    for seed, arm, folder, done in evolve_arms(folders, a.seeds, ARMS, spec_of):
        results[(arm, seed)] = r = measure(evodyn, folder, a.threads)
        if arm == "genes":
            lineages[seed] = lineage_genes(folder, SHIPPED)
        print(f"seed {seed} {arm:5s} ({done}): error {r['error']:.1f}, success {r['success']:.2f}", flush=True)
    n = len(a.seeds)
    passing = {arm: sum(results[(arm, s)]["passes"] for s in a.seeds) for arm in ARMS}
    median = {arm: statistics.median(results[(arm, s)]["error"] for s in a.seeds) for arm in ARMS}
    better = passing["genes"] > passing["fixed"] or (passing["genes"] == passing["fixed"] and
                                                     median["genes"] < median["fixed"])
    p = fisher_exact_p(passing["genes"], n, passing["fixed"], n)
    report = (f"{table(results, a.seeds, ARMS, COLUMNS, SHIPPED)}\n\nPassing (error at T below {ERROR_BAR:.0f} px² and success at least "
              f"{SUCCESS_BAR:.0%}): body genes {passing['genes']} of {n}, shipped body {passing['fixed']} of {n} "
              f"(Fisher's exact p = {p:.3g}); median error at T {median['genes']:.1f} against {median['fixed']:.1f}. "
              f"Co-evolution does better: {'yes' if better else 'no'}.\n")
    write_atomically(REPO / a.out / "table.md", report)
    gene_figure(figures / f"{prefix}_genes.png", lineages, SHIPPED, "Chemotaxis body genes of each generation's best genome",
                "shipped agent", unit=lambda gene: " (rad)" if gene.endswith("angle") else " (px)")
    outcome_figure(figures / f"{prefix}_outcomes.png", results, ARM_LOOKS, "success", "error",
                   ("success from 100 random starts", "error at T over 100 draws (px²)",
                    "Evolved chemotaxis agents per run\n(a run passes below the dotted bar and right of the dotted line)"),
                   decorate_outcomes)
    print("\n" + report)
    print(f"table: {REPO / a.out / 'table.md'}; figures: {figures}/{prefix}_genes.png, {prefix}_outcomes.png")


if __name__ == "__main__":
    main()
