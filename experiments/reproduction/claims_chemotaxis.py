"""Section 3.2, Figs. 1-3: what evolved chemotactic agents do."""
from collections import Counter

from . import figures, measures, plan
from .claims import Claim, Finding, PARTLY, REPRODUCED, NOT, counts_text, decide, number, rate_text, table

SECTION = "3 Chemotaxis"
STANDARD = "chemotaxis_standard"
# The conditions behind section 3.2's remarks on the evaluation are standard runs with one setting
# changed (claims_evaluation.py); their agents are evolved chemotactic agents too, so the behavioural
# claims count them, which takes those claims past 20 agents at paper scale.
CONDITIONS = tuple(e.name for e in plan.EXPERIMENTS if e.config == "configs/chemotaxis.toml" and e.sets)
BILATERAL = ("chemotaxis_standard", "chemotaxis_crossover", "chemotaxis_selection", "chemotaxis_random",
             "chemotaxis_mutation_0.0002", "chemotaxis_mutation_0.008", "chemotaxis_mutation_0.08", *CONDITIONS)
SINGLE = ("chemotaxis_single_sensor_5", "chemotaxis_single_sensor_6")
NEAR_CLASSES = ("stop", "small circle", "orbit", "patrol")
STARTS = 100
FINDS = 0.8           # share of random starts that end within the success radius
SUCCESSFUL_AGENT = 0.5
PATH_STARTS = 10
ZOOM = 70             # px either side of the patch in near-patch views
LOOP_TURNS = 2.0
LOOP_CORRELATION = 0.3
SWITCHING = 0.25      # share of an agent's starts on which it switches from klinotaxis to tropotaxis


def agents(study, experiments):
    return [r for e in experiments for r in study.runs(e)]


def most_common(counts, exclude=("none", "never arrived")):
    counts = Counter({k: v for k, v in counts.items() if k not in exclude})
    return counts.most_common(1)[0][0] if counts else None


def paths(study, run, name, **replay):
    out = study.scratch(run, name)
    trials = measures.chemotaxis_replay(study.evodyn, run.genome, out, **replay)
    return [trials[k] for k in sorted(trials)]


def tropotaxis(study):
    rows, finds, tropo = [], [], []
    for r in study.runs(STANDARD):
        b = study.behavior(r, STARTS)
        strategy = most_common(b["far_approach_classes"])
        finds.append(b["success_fraction"] >= FINDS)
        tropo.append(strategy == "tropotaxis")
        rows.append((r.name, f"{100 * b['success_fraction']:.0f}%", f"{100 * b['remains_fraction']:.0f}%",
                     number(b["mean_squared_distance"]), counts_text(b["far_approach_classes"])))
    numbers = table(["agent", f"ends within success radius (of {STARTS} random starts)", "still there at 2T",
                     "mean squared final distance", "approach far from the patch"], rows)
    best = min(study.runs(STANDARD), key=lambda r: r.result["rescored"])
    half, patch = study.arena(best)
    trials = paths(study, best, "paths", random_starts=PATH_STARTS)
    figures.save(study.figure("fig1_tropotaxis.png"),
                 [figures.path_panel(f"Fig. 1: {best.name} from {PATH_STARTS} random starts", trials, half, patch)],
                 width=520, row_height=520)
    verdict = decide(all(finds) and all(tropo), any(finds))
    both = sum(f and t for f, t in zip(finds, tropo))
    why = (f"{rate_text(sum(finds), len(finds))} standard agents find the patch from at least {FINDS:.0%} of "
           f"random starts; {both} of them approach it mostly by tropotaxis")
    return Finding(verdict, why + ".", numbers, ["fig1_tropotaxis.png"])


def near_patch(study, experiments=BILATERAL, prefix=""):
    dominant, rows = {}, []
    candidates = agents(study, experiments)
    for r in candidates:
        b = study.behavior(r, STARTS)
        if b["success_fraction"] < SUCCESSFUL_AGENT:
            continue
        label = most_common(b["near_patch_classes"])
        dominant[r.name] = (r, label, b)
        rows.append((r.name, f"{100 * b['success_fraction']:.0f}%", label, counts_text(b["near_patch_classes"])))
    seen = sorted({label for _, label, _ in dominant.values() if label in NEAR_CLASSES})
    numbers = table(["agent", "finds the patch", "usual near-patch class", "classes over all arrivals"], rows)
    numbers += ["", f"Agents that find the patch from at least {SUCCESSFUL_AGENT:.0%} of starts: {len(dominant)} of "
                    f"{len(candidates)}; paper classes seen as an agent's usual behaviour: {', '.join(seen) or 'none'}."]
    panels = []
    for cls in NEAR_CLASSES:
        example = next(((r, t) for r, label, b in dominant.values() for t in b["trials"]
                        if t["near_patch"]["class"] == cls and label == cls), None)
        example = example or next(((r, t) for r, _, b in dominant.values() for t in b["trials"]
                                   if t["near_patch"]["class"] == cls), None)
        if example is None:
            panels.append(figures.path_panel(f"{cls}: not seen", [], 217.5, 10, zoom=ZOOM))
            continue
        r, t = example
        half, patch = study.arena(r)
        trial = paths(study, r, f"near-{cls.replace(' ', '_')}", starts=[t["start"]],
                      duration=2 * r.config["task.duration"])
        panels.append(figures.path_panel(f"{cls} ({r.name})", trial, half, patch, zoom=ZOOM))
    figure = f"{prefix}fig2_near_patch.png"
    figures.save(study.figure(figure), panels, columns=2, width=760, row_height=380)
    verdict = REPRODUCED if len(seen) >= 3 else PARTLY if len(seen) == 2 else NOT
    why = (f"{len(seen)} of the paper's four near-patch classes {'is' if len(seen) == 1 else 'are'} the usual "
           f"behaviour of some agent that finds the patch (agents that do: {len(dominant)} of {len(candidates)})")
    return Finding(verdict, why + ".", numbers, [figure])


def klinotaxis(study, experiments=BILATERAL, prefix=""):
    rows, switching = [], []
    for r in agents(study, experiments):
        b = study.behavior(r, STARTS)
        share = b["klinotaxis_to_tropotaxis"] / len(b["trials"])
        if share >= SWITCHING:
            switching.append(r)
        rows.append((r.name, f"{100 * share:.0f}%", counts_text(b["far_approach_classes"])))
    numbers = table(["agent", "starts with klinotaxis far, tropotaxis near", "approach far from the patch"], rows)
    found = []
    if switching:
        r = max(switching, key=lambda a: study.behavior(a, STARTS)["klinotaxis_to_tropotaxis"])
        t = next(t for t in study.behavior(r, STARTS)["trials"]
                 if t["approach"]["far"]["class"] == "klinotaxis" and t["approach"]["near"]["class"] == "tropotaxis")
        half, patch = study.arena(r)
        trial = paths(study, r, "klinotaxis", starts=[t["start"]])
        figure = f"{prefix}fig3_klinotaxis.png"
        figures.save(study.figure(figure),
                     [figures.path_panel(f"Fig. 3: {r.name}, klinotaxis then tropotaxis", trial, half, patch)],
                     width=520, row_height=520)
        found = [figure]
    verdict = REPRODUCED if len(switching) >= 2 else PARTLY if switching else NOT
    why = (f"{rate_text(len(switching), len(rows))} agents switch from klinotaxis to tropotaxis on at least "
           f"{SWITCHING:.0%} of their starts")
    return Finding(verdict, why + ".", numbers, found)


def single_sensor(study):
    rows, loops_all, effective_all, panels = [], [], [], []
    for r in agents(study, SINGLE):
        b = study.behavior(r, STARTS)
        trials = paths(study, r, "paths", random_starts=PATH_STARTS)
        radius = r.config["task.success_radius"]
        shapes = [measures.looping(t, radius) for t in trials]
        looping = [s["turns"] >= LOOP_TURNS and (s["radius_distance_correlation"] or 0) >= LOOP_CORRELATION
                   for s in shapes]
        loops_all.append(sum(looping) >= len(looping) / 2)
        effective_all.append(b["success_fraction"] >= SUCCESSFUL_AGENT)
        correlations = [s["radius_distance_correlation"] for s in shapes if s["radius_distance_correlation"] is not None]
        rows.append((r.name, f"{100 * b['success_fraction']:.0f}%",
                     number(sum(s["turns"] for s in shapes) / len(shapes)),
                     number(sum(correlations) / len(correlations)) if correlations else "-",
                     f"{sum(looping)} of {len(looping)}", counts_text(b["near_patch_classes"])))
        half, patch = study.arena(r)
        panels.append(figures.path_panel(f"{r.name}: {PATH_STARTS} random starts", trials, half, patch))
    numbers = table(["agent", f"finds the patch (of {STARTS})", "full turns before arrival (mean)",
                     "loop radius vs distance (Spearman, mean)", "starts with shrinking loops", "near-patch classes"],
                    rows)
    figures.save(study.figure("fig_single_sensor.png"), panels, columns=2, width=760, row_height=380)
    verdict = decide(all(loops_all) and all(effective_all), any(loops_all))
    held = sum(loops and finds for loops, finds in zip(loops_all, effective_all))
    why = (f"{rate_text(sum(loops_all), len(loops_all))} single-sensor agents loop with a radius that shrinks near "
           f"the patch on half their paths or more; {held} of them also find the patch from at least "
           f"{SUCCESSFUL_AGENT:.0%} of starts")
    return Finding(verdict, why + ".", numbers, ["fig_single_sensor.png"])


CLAIMS = [
    Claim("Evolved agents find the patch from arbitrary starts by tropotaxis (Fig. 1)", SECTION,
          "Almost all of these employed variations of the obvious strategy of turning toward the side of the "
          "stronger chemical signal while moving forward. This strategy is known as tropotaxis ... this agent "
          "quickly finds the patch, regardless of the agent's initial location and orientation.",
          f"Each standard run's best is played from {STARTS} random starts (`evodyn analyze behavior`). Reproduced "
          f"if every agent ends within the success radius from at least {FINDS:.0%} of them and tropotaxis is its "
          "most common approach far from the patch; partly if some agent meets the first condition; otherwise not.",
          (STANDARD,), tropotaxis),
    Claim("Near the patch, agents fall into four classes: stop, small circle, orbit, patrol (Fig. 2)", SECTION,
          "the exact behavior near the patch fell into four distinct classes: Some agents come to a complete stop, "
          "some move in a small circle, some orbit the patch at different distances, and some repeatedly cross the "
          "patch, \"patrolling\" it",
          f"Over the bests of all bilateral runs that find the patch from at least {SUCCESSFUL_AGENT:.0%} of "
          f"{STARTS} random starts, each agent's usual near-patch class is counted. Reproduced if at least three of "
          "the four classes occur; partly if two; otherwise not.", (STANDARD,), near_patch),
    Claim("Some agents use klinotaxis far from the patch and switch to tropotaxis near it (Fig. 3)", SECTION,
          "In several runs, solutions emerged that were rather different in character ... At large distances, the "
          "agent moved from side to side ... This behavior is similar to klinotaxis ... Near the food patch, these "
          "oscillations ceased and the agent exhibited the more common tropotaxis",
          f"Reproduced if at least two bilateral agents switch from klinotaxis to tropotaxis on at least "
          f"{SWITCHING:.0%} of {STARTS} random starts; partly if one; otherwise not. (The classes are `evodyn analyze "
          "behavior`'s; docs/BEHAVIOR_LABELS.md checks them against labels by eye, and finds that the approach rule "
          "does not see slow, wide swings.)", (STANDARD,), klinotaxis),
    Claim("Single-sensor agents move in loops whose radius shrinks as the signal grows", SECTION,
          "we found that the best solution was to move in large loops throughout the environment, decreasing the "
          "radius of the loop as the strength of the chemical signal increases and eventually coming to a stop when "
          "the signal becomes sufficiently strong near the patch. In the environment that we have considered here, "
          "this turns out to be a reasonably effective strategy.",
          f"From {PATH_STARTS} random starts, a path loops with shrinking radius if before arriving it turns through "
          f"at least {LOOP_TURNS:g} full turns and its loop radius (path length / heading change per 5 time units) "
          f"has a Spearman correlation of at least {LOOP_CORRELATION} with the distance to the patch. Reproduced if "
          f"for every single-sensor agent at least half of its paths loop so and it finds the patch from at least "
          f"{SUCCESSFUL_AGENT:.0%} of {STARTS} random starts; partly if some agent loops so; otherwise not.",
          SINGLE, single_sensor),
]
