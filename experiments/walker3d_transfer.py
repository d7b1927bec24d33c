#!/usr/bin/env python3
"""Do planar walkers walk the physical 3-D insect? Transfer, fine-tuning and evolution from scratch.

The genomes: the five reflexive hexapods of the walker acceptance at the Appendix budget (the shipped
body's runs of docs/COEVOLUTION.md, runs/coevolution-appendix/coevolution-fixed-seedN/best.json),
and, described beside them, the stable tripod evolved on a co-evolved body (coevolution-evolved-seed1).
Each is walked from starts 0-9 (`--seed 1`) for 220 time units on its planar body and, unchanged, on
the 3-D insect (`evodyn replay --starts 10 [--task walker3d]`); then fine-tuned on the 3-D insect
(configs/walker3d_finetune.toml with run.from the genome, run seed N: 10,000 trials) and walked again;
and walker3d is evolved from scratch (configs/walker3d.toml, seeds 1-3).

    /usr/bin/python3 experiments/walker3d_transfer.py [--seeds 1 2 3 4 5] [--scratch 1 2 3]
        [--source runs/coevolution-appendix] [--out runs/walker3d-transfer] [--figures docs/figures]

The rules, fixed before the runs they judge (the transfer of seed 1 had been measured, docs/TRANSFER.md):
a genome transfers when its mean speed on the 3-D insect is at least 60% of its planar mean speed over
the same ten starts and none of the ten walks puts the belly on the floor; it is fine-tuned when the
fine-tuned genome reaches 90% of the planar speed under the same condition; a from-scratch seed walks
when its mean speed is positive with no fall in ten walks. Issue 20 asks for 4 of 5, 4 of 5 and 1 of 3.
Resumable: finished runs are reused, interrupted ones resumed, and walks already measured are kept.
"""
import argparse
import json
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from reproduction.coevolution import pyplot  # noqa: E402
from reproduction.plan import Experiment, RunSpec  # noqa: E402
from reproduction.report import write_atomically  # noqa: E402
from reproduction.runs import Evodyn, RunFolders  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
WALKS = 10
WALK = 220.0
TRANSFER_SHARE = 0.6
FINETUNED_SHARE = 0.9
LEGS = ["L1", "L2", "L3", "R1", "R2", "R3"]
STAGES = ["push", "falling", "stable", "tripod", "pronk"]


def measure(evodyn, genome, out, task=None):
    """Walks `genome` from starts 0-9 (the planar body, or `task`) and summarises the ten walks."""
    summary = out / "summary.json"
    if not summary.exists():
        extra = ["--task", task] if task else []
        evodyn("replay", "--genome", genome, *extra, "--starts", WALKS, "--seed", 1, "--duration", WALK,
               "--out", out)
    walks = json.loads(summary.read_text())["walks"]
    speeds = [w["distance"] / w["duration"] for w in walks]
    # On the 3-D insect a fall is the belly on the floor; on the planar one the stability rule's.
    falls = [w["falls"] if "falls" in w else w["gait"].get("falls") or 0 for w in walks]
    return {
        "speed": sum(speeds) / len(speeds), "speed_min": min(speeds), "speed_max": max(speeds),
        "walks_with_falls": sum(f > 0 for f in falls), "falls": sum(falls),
        "tripods": sum(bool(w["gait"].get("tripod")) for w in walks),
        "stable_tripods": sum(bool(w["gait"].get("tripod")) and f == 0 for w, f in zip(walks, falls)),
        "slip": mean_of(walks, "slip"), "roll": max_of(walks, "max_roll_degrees"),
        "pitch": max_of(walks, "max_pitch_degrees"),
        "drift": mean_of(walks, "heading_drift_degrees", abs),
        "duty": sum(w["gait"]["duty_factor"] for w in walks) / len(walks),
        "frequency": sum(w["gait"]["step_frequency"] for w in walks) / len(walks),
        "phases": circular_phases(walks),
    }


def mean_of(walks, key, f=lambda x: x):
    values = [f(w[key]) for w in walks if key in w]
    return sum(values) / len(values) if values else None


def max_of(walks, key):
    values = [w[key] for w in walks if key in w]
    return max(values) if values else None


def circular_phases(walks):
    """Each leg's swing phase relative to L1 (cycles), averaged on the circle over the walks."""
    phases = {}
    for leg in LEGS:
        angles = [2 * math.pi * p for w in walks if (p := w["gait"].get("phases", {}).get(leg)) is not None]
        if angles:
            x, y = sum(map(math.cos, angles)), sum(map(math.sin, angles))
            phases[leg] = (math.atan2(y, x) / (2 * math.pi)) % 1.0
    return phases


def passes(three_d, planar_speed, share):
    return three_d["walks_with_falls"] == 0 and three_d["speed"] >= share * planar_speed


def cell(x, digits=3):
    return "-" if x is None else f"{x:.{digits}f}"


def row(name, m, planar_speed=None):
    share = f"{100 * m['speed'] / planar_speed:.0f}%" if planar_speed else "-"
    return (f"| {name} | {m['speed']:.3f} ({m['speed_min']:.3f} .. {m['speed_max']:.3f}) | {share} | "
            f"{m['walks_with_falls']} of {WALKS} ({m['falls']}) | {m['tripods']} of {WALKS} | {cell(m['slip'])} | "
            f"{degrees_cell(m['roll'], m['pitch'])} | {'-' if m['drift'] is None else format(m['drift'], '.1f') + '°'} | "
            f"{m['duty']:.2f} | "
            f"{m['frequency']:.3f} |")


HEADER = ("| genome, body | speed, mean (min .. max) | of planar | walks with a fall (falls) | tripod verdicts | "
          "slip | largest roll, pitch | heading drift, mean abs. | duty factor | steps per time unit |\n"
          "|---|---|---|---|---|---|---|---|---|---|")


def phase_cell(phase):
    # A phase of 0.998 is L1's own: printed 0.00, not 1.00.
    return "-" if phase is None else f"{round(phase, 2) % 1.0:.2f}"


def degrees_cell(roll, pitch):
    return "-" if roll is None else f"{roll:.1f}°, {pitch:.1f}°"


def phase_table(results):
    lines = ["| genome, body | " + " | ".join(LEGS) + " |", "|---|" + "---|" * len(LEGS)]
    for name, bodies in results.items():
        for body, m in bodies.items():
            if m is not None:
                lines.append(f"| {name}, {body} | " + " | ".join(phase_cell(m['phases'].get(l)) for l in LEGS) + " |")
    return "\n".join(lines)


def speed_figure(path, results):
    plt = pyplot()
    names = list(results)
    bodies = [("planar", "planar insect", "#888888"), ("transferred", "3-D, unchanged", "#1f77b4"),
              ("fine-tuned", "3-D, fine-tuned", "#d62728")]
    fig, axis = plt.subplots(figsize=(8, 4))
    width = 0.27
    for k, (body, label, colour) in enumerate(bodies):
        xs = [i + (k - 1) * width for i in range(len(names))]
        means = [results[n][body]["speed"] if results[n].get(body) else 0 for n in names]
        low = [m - results[n][body]["speed_min"] if results[n].get(body) else 0 for n, m in zip(names, means)]
        high = [results[n][body]["speed_max"] - m if results[n].get(body) else 0 for n, m in zip(names, means)]
        axis.bar(xs, means, width, yerr=[low, high], color=colour, label=label, capsize=2)
        for x, n in zip(xs, names):
            m = results[n].get(body)
            if m and m["walks_with_falls"]:
                axis.annotate(f"{m['walks_with_falls']}F", (x, m["speed_max"]), ha="center", va="bottom", fontsize=7)
    axis.set_xticks(range(len(names)), names, fontsize=8)
    axis.set_ylabel(f"speed over {WALK:.0f} time units")
    axis.set_title(f"Planar walkers on the 3-D insect, {WALKS} starts each (nF: walks with a fall)")
    axis.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def film(evodyn, name, planar_genome, tuned_genome, out, figures):
    """The genome unchanged and fine-tuned on the 3-D insect, side by side: a video and a filmstrip."""
    import subprocess
    plt = pyplot()
    clips = []
    for label, genome in (("unchanged", planar_genome), ("fine-tuned", tuned_genome)):
        folder = out / f"{name}-{label}"
        if not (folder / "video.mp4").exists():
            evodyn("render", "--genome", genome, "--task", "walker3d", "--duration", 40, "--speed", 4, "--fps", 10,
                   "--width", 320, "--height", 240, "--camera-distance", 60, "--azimuth", 60, "--elevation", -20,
                   "--frames-every", 0, "--filmstrip-frames", 5, "--out", folder)
        clips.append(folder)
    subprocess.run(["ffmpeg", "-loglevel", "error", "-y", "-i", clips[0] / "video.mp4", "-i", clips[1] / "video.mp4",
                    "-filter_complex", "[0:v][1:v]hstack", "-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "28",
                    figures / "transfer-side-by-side.mp4"], check=True)
    fig, axes = plt.subplots(2, 1, figsize=(10, 4.6))
    for axis, folder, label in zip(axes, clips, ("unchanged", "fine-tuned on the 3-D insect")):
        axis.imshow(plt.imread(folder / "filmstrip.png"))
        axis.set_title(f"{name}, {label}", fontsize=9)
        axis.axis("off")
    fig.tight_layout()
    fig.savefig(figures / "transfer-side-by-side.png", dpi=110)


def gait_figure(path, name, walks):
    """Walk 0's gait diagram on the planar insect, on the 3-D insect unchanged, and fine-tuned."""
    plt = pyplot()
    panels = [("planar", "planar insect"), ("3d", "3-D insect, unchanged"), ("finetuned", "3-D insect, fine-tuned")]
    fig, axes = plt.subplots(len(panels), 1, figsize=(9, 3.1 * len(panels)))
    for axis, (suffix, label) in zip(axes, panels):
        axis.imshow(plt.imread(walks / f"{name}-{suffix}" / "gait_0.png"))
        axis.set_title(f"{name}, {label} (start 0)", fontsize=9)
        axis.axis("off")
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4, 5], help="the acceptance runs transferred")
    p.add_argument("--scratch", type=int, nargs="*", default=[1, 2, 3], help="seeds of walker3d from scratch")
    p.add_argument("--source", default="runs/coevolution-appendix")
    p.add_argument("--out", default="runs/walker3d-transfer")
    p.add_argument("--figures", default="docs/figures")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--evodyn", default="build/bin/evodyn")
    a = p.parse_args()

    evodyn = Evodyn(a.evodyn, REPO)
    out, source = REPO / a.out, Path(a.source)
    sources = {f"fixed-seed{s}": (s, source / f"coevolution-fixed-seed{s}" / "best.json") for s in a.seeds}
    sources["evolved-seed1"] = (1, source / "coevolution-evolved-seed1" / "best.json")
    finetune = RunFolders(evodyn, out / "finetune", a.threads)
    scratch = RunFolders(evodyn, out / "scratch", a.threads)

    results, tuned_genomes = {}, {}
    for name, (seed, genome) in sources.items():
        arm = name.rsplit("-seed", 1)[0]
        spec = RunSpec(Experiment(arm, "configs/walker3d_finetune.toml", "walker", {}), seed, (f"run.from={genome}",))
        planar = measure(evodyn, genome, out / "walks" / f"{name}-planar")
        transferred = measure(evodyn, genome, out / "walks" / f"{name}-3d", task="walker3d")
        done = finetune.bring_up_to_date(spec)
        tuned_genomes[name] = finetune.folder(spec) / "best.json"
        tuned = measure(evodyn, tuned_genomes[name], out / "walks" / f"{name}-finetuned")
        results[name] = {"planar": planar, "transferred": transferred, "fine-tuned": tuned}
        print(f"{name} (fine-tune {done}): planar {planar['speed']:.3f}, 3-D {transferred['speed']:.3f} "
              f"({transferred['walks_with_falls']} falling walks), fine-tuned {tuned['speed']:.3f} "
              f"({tuned['walks_with_falls']} falling walks)", flush=True)

    from_scratch, stages = {}, {}
    for seed in a.scratch:
        spec = RunSpec(Experiment("walker3d", "configs/walker3d.toml", "walker", {}), seed)
        done = scratch.bring_up_to_date(spec)
        from_scratch[seed] = measure(evodyn, scratch.folder(spec) / "best.json", out / "walks" / f"scratch-seed{seed}")
        # The paper's evolutionary stages, from each tenth generation's best walked three times.
        stages[seed] = evodyn.json("analyze", "stages", "--run", scratch.folder(spec).relative_to(REPO), "--walks", 3,
                                   "--every", 10,
                                   "--figure", REPO / a.figures / f"transfer-scratch-stages-seed{seed}.png")
        print(f"scratch seed {seed} ({done}): {from_scratch[seed]['speed']:.3f}", flush=True)

    accepted = [n for n in results if n.startswith("fixed-")]
    transfers = [n for n in accepted if passes(results[n]["transferred"], results[n]["planar"]["speed"], TRANSFER_SHARE)]
    tuned = [n for n in accepted if passes(results[n]["fine-tuned"], results[n]["planar"]["speed"], FINETUNED_SHARE)]
    walking = [s for s, m in from_scratch.items() if m["speed"] > 0 and m["walks_with_falls"] == 0]
    lines = ["## Walks, " + f"{WALKS} starts of {WALK:.0f} time units each", "", HEADER]
    for name, bodies in results.items():
        planar_speed = bodies["planar"]["speed"]
        lines.append(row(f"{name}, planar", bodies["planar"]))
        lines.append(row(f"{name}, 3-D unchanged", bodies["transferred"], planar_speed))
        lines.append(row(f"{name}, 3-D fine-tuned", bodies["fine-tuned"], planar_speed))
    for seed, m in from_scratch.items():
        lines.append(row(f"walker3d from scratch, seed {seed}", m))
    lines += ["", "## From scratch: the first generation (of every tenth) in each evolutionary stage", "",
              "| seed | " + " | ".join(STAGES) + " | in the paper's order |", "|---|" + "---|" * (len(STAGES) + 1)]
    for seed, s in stages.items():
        firsts = [str(s["first"].get(stage)) if s["first"].get(stage) is not None else "never" for stage in STAGES]
        lines.append(f"| {seed} | " + " | ".join(firsts) + f" | {'yes' if s['in_order'] else 'no'} |")
    lines += ["", "## Swing phases relative to L1 (cycles, circular mean over the walks)", "", phase_table(results),
              "", "## Verdicts", "",
              f"- Transfer (3-D speed >= {TRANSFER_SHARE:.0%} of planar, no fall in {WALKS} walks): "
              f"{len(transfers)} of {len(accepted)} ({', '.join(transfers) or 'none'}); issue 20 asks for 4 of 5.",
              f"- Fine-tuned (>= {FINETUNED_SHARE:.0%} of planar, no fall): {len(tuned)} of {len(accepted)} "
              f"({', '.join(tuned) or 'none'}); issue 20 asks for 4 of 5.",
              f"- From scratch (forward, no fall): {len(walking)} of {len(from_scratch)} "
              f"({', '.join(f'seed {s}' for s in walking) or 'none'}); issue 20 asks for 1 of 3."]
    report = "\n".join(lines) + "\n"
    write_atomically(out / "table.md", report)
    figures = REPO / a.figures
    figures.mkdir(parents=True, exist_ok=True)
    speed_figure(figures / "transfer-speeds.png", results)
    filmed = max(accepted, key=lambda n: results[n]["fine-tuned"]["speed"])
    film(evodyn, filmed, sources[filmed][1], tuned_genomes[filmed], out / "film", figures)
    gait_figure(figures / "transfer-gaits.png", filmed, out / "walks")
    print("\n" + report)
    print(f"table: {out / 'table.md'}; figure: {figures / 'transfer-speeds.png'}")


if __name__ == "__main__":
    main()
