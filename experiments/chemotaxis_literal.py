#!/usr/bin/env python3
"""Chemotaxis as the paper states it against the model evodyn chose: which input scale evolves, and how do the agents behave?

The paper's sensory neurons take "an external input equal to the intensity of the chemical
signal", and its trials run "a fixed number of time-steps" from "a number of predetermined
locations". evodyn's chosen model (configs/chemotaxis.toml) reads the intensity through a log
transform, 20 (1 + log10 I / 5), from eight starts near and far, with T jittered by 25%. The
literal model (configs/chemotaxis_literal.toml) feeds scale x I, from four far starts, with T fixed.
The paper does not give the intensity's absolute scale, so it is swept: the input at the patch
centre is SCALES (the intensity 1 there, about 1e-4 at 100 px, 1e-5 in the far corners). A further
arm keeps the chosen log input under the literal evaluation, to tell the input's effect from the
evaluation's. Every run: the Appendix budget (48,000 trials, population 500), seeds 1..n. The
chosen model's runs are those of experiments/chemotaxis_coevolution.py's fixed arm (same config,
same seeds), reused when present.

Every evolved agent is judged on the same ground, whatever it was evolved on: 100 random starts
it never saw, T = 100 (`evodyn analyze behavior --starts 100 --seed 1000`).

The rules, fixed before any run of the literal model:
  - an agent finds the patch when it ends within the success radius (20 px) from at least 80% of
    the random starts (claim 1's bar in docs/REPRODUCTION.md);
  - a model evolves chemotaxis when at least 2 of its 3 seeds find the patch;
  - an agent switches from klinotaxis to tropotaxis (claim 3) when it does so on at least 25% of
    its starts (the report's rule);
  - the scale chosen is the one with the most agents finding the patch, ties broken by the lower
    median mean squared distance at T;
  - the literal model reproduces klinotaxis where the chosen one does not when some literal agent
    switches and no agent of the chosen model does.

    python3 experiments/chemotaxis_literal.py [--seeds 1 2 3] [--scales 10 100 1000 10000 100000]

Writes runs/chemotaxis-literal/table.md and docs/figures/chemotaxis-literal-paths.png. Resumable:
finished runs are reused, interrupted ones resumed.
"""
import argparse
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from reproduction import figures, measures  # noqa: E402
from reproduction.plan import Experiment, RunSpec  # noqa: E402
from reproduction.report import write_atomically  # noqa: E402
from reproduction.runs import Evodyn, RunFolders  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
LITERAL, CHOSEN = "configs/chemotaxis_literal.toml", "configs/chemotaxis.toml"
FINDS, SEEDS_NEEDED, SWITCHING = 0.8, 2, 0.25
JUDGE_STARTS, JUDGE_SEED, PATH_STARTS = 100, 1000, 10


class Arm:
    def __init__(self, name, label, config, assignments=(), runs_dir=None):
        self.name, self.label, self.config, self.assignments = name, label, config, tuple(assignments)
        self.runs_dir = runs_dir  # None: the sweep's own folder
        self.literal_input = config == LITERAL and not any("sensor_transform" in a for a in assignments)

    def spec(self, seed):
        return RunSpec(Experiment(self.name, self.config, "chemotaxis", {}), seed, self.assignments)


def arms(scales):
    chosen = Arm("chemotaxis-fixed", "chosen: log input, 8 starts, T jittered", CHOSEN,
                 runs_dir="runs/chemotaxis-coevolution")
    log_literal = Arm("literal-log", "log input, literal evaluation", LITERAL,
                      ("task.sensor_transform=log", "task.sensor_gain=20"))
    linear = [Arm(f"literal-linear-{s:g}", f"literal: input {s:g} x intensity", LITERAL, (f"task.sensor_gain={s:g}",))
              for s in scales]
    return [chosen, log_literal, *linear]


def judge(evodyn, folder):
    b = evodyn.json("analyze", "behavior", "--genome", folder / "best.json", "--starts", JUDGE_STARTS,
                    "--seed", JUDGE_SEED)
    switching = b["klinotaxis_to_tropotaxis"] / len(b["trials"])
    return {"success": b["success_fraction"], "remains": b["remains_fraction"], "msd": b["mean_squared_distance"],
            "far": b["far_approach_classes"], "near": b["near_patch_classes"], "switching": switching,
            "finds": b["success_fraction"] >= FINDS, "switches": switching >= SWITCHING}


def counts_text(counts):
    return ", ".join(f"{k} {v}" for k, v in sorted(counts.items(), key=lambda kv: -kv[1]) if v) or "none"


def table(arm_list, seeds, results):
    lines = ["| model | seed | finds the patch (of 100) | still there at 2T | mean squared distance at T (px²) "
             "| approach far from the patch | near-patch classes | klinotaxis then tropotaxis |",
             "|---|---|---|---|---|---|---|---|"]
    for arm in arm_list:
        for seed in seeds:
            r = results[(arm.name, seed)]
            lines.append(f"| {arm.label} | {seed} | {100 * r['success']:.0f} | {100 * r['remains']:.0f} | {r['msd']:,.0f} "
                         f"| {counts_text(r['far'])} | {counts_text(r['near'])} | {100 * r['switching']:.0f}% |")
    return "\n".join(lines)


def verdicts(arm_list, seeds, results):
    summary = {}
    for arm in arm_list:
        rows = [results[(arm.name, s)] for s in seeds]
        summary[arm.name] = {"finding": sum(r["finds"] for r in rows), "switching": sum(r["switches"] for r in rows),
                             "median_msd": statistics.median(r["msd"] for r in rows)}
    lines = ["| model | agents finding the patch | evolves chemotaxis | agents switching klinotaxis to tropotaxis "
             "| median mean squared distance (px²) |", "|---|---|---|---|---|"]
    for arm in arm_list:
        s = summary[arm.name]
        lines.append(f"| {arm.label} | {s['finding']} of {len(seeds)} | {'yes' if s['finding'] >= SEEDS_NEEDED else 'no'} "
                     f"| {s['switching']} of {len(seeds)} | {s['median_msd']:,.0f} |")
    literal = [a for a in arm_list if a.literal_input]
    best = min(literal, key=lambda a: (-summary[a.name]["finding"], summary[a.name]["median_msd"]))
    chosen_switch = summary[arm_list[0].name]["switching"]
    literal_switch = sum(summary[a.name]["switching"] for a in literal)
    lines += ["", f"Scale chosen by the rule: **{best.label}** ({summary[best.name]['finding']} of {len(seeds)} "
                  f"agents find the patch).",
              f"Klinotaxis: {literal_switch} literal agents switch, {chosen_switch} of the chosen model's; the literal "
              f"model reproduces klinotaxis where the chosen one does not: "
              f"**{'yes' if literal_switch > 0 and chosen_switch == 0 else 'no'}**."]
    return "\n".join(lines), best


def path_figure(evodyn, path, arm_list, seeds, results, folder_of, scratch):
    panels = []
    for arm in arm_list:
        seed = max(seeds, key=lambda s: (results[(arm.name, s)]["success"], -results[(arm.name, s)]["msd"]))
        genome = folder_of(arm, seed) / "best.json"
        trials = measures.chemotaxis_replay(evodyn, genome, scratch / f"{arm.name}-seed{seed}",
                                            random_starts=PATH_STARTS, seed=JUDGE_SEED)
        half = measures.model_numeric(REPO, "chemotaxis.xml", "arena_half_width")
        patch = measures.model_numeric(REPO, "chemotaxis.xml", "patch_radius")
        panels.append(figures.path_panel(f"{arm.label}, seed {seed}", [trials[k] for k in sorted(trials)], half, patch))
    figures.save(path, panels, columns=3, width=1200, row_height=400)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    p.add_argument("--scales", type=float, nargs="+", default=[10, 100, 1000, 10000, 100000])
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--out", default="runs/chemotaxis-literal")
    p.add_argument("--figures", default="docs/figures")
    p.add_argument("--evodyn", default="build/bin/evodyn")
    a = p.parse_args()
    evodyn = Evodyn(a.evodyn, REPO)
    arm_list = arms(a.scales)
    folders = {d: RunFolders(evodyn, REPO / d, a.threads) for d in {a.out, *(x.runs_dir for x in arm_list if x.runs_dir)}}
    folders_of = lambda arm: folders[arm.runs_dir or a.out]
    folder_of = lambda arm, seed: folders_of(arm).folder(arm.spec(seed))
    results = {}
    for seed in a.seeds:
        for arm in arm_list:
            done = folders_of(arm).bring_up_to_date(arm.spec(seed))
            results[(arm.name, seed)] = r = judge(evodyn, folder_of(arm, seed))
            print(f"{arm.name} seed {seed} ({done}): finds {r['success']:.2f}, msd {r['msd']:.0f}, "
                  f"switching {r['switching']:.2f}", flush=True)
    summary, _ = verdicts(arm_list, a.seeds, results)
    report = (f"{summary}\n\nEach agent judged from {JUDGE_STARTS} random starts (seed {JUDGE_SEED}), T = 100:\n\n"
              f"{table(arm_list, a.seeds, results)}\n")
    write_atomically(REPO / a.out / "table.md", report)
    figure = REPO / a.figures / "chemotaxis-literal-paths.png"
    path_figure(evodyn, figure, arm_list, a.seeds, results, folder_of, REPO / a.out / "paths")
    print("\n" + report)
    print(f"table: {REPO / a.out / 'table.md'}; figure: {figure}")


if __name__ == "__main__":
    main()
