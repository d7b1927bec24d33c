"""Section 5, Figs. 11-13: evolved leg and hexapod controllers."""
import math
import statistics

from . import figures, measures
from .claims import (Claim, Finding, PARTLY, REPRODUCED, NOT, NOT_RUN, best_table, count_lines, count_rule, decide,
                     number, rate_text, spread_text, table, yes_no)

SECTION = "5 Locomotion"
LEGS = {"reflexive": "leg_reflexive", "CPG": "leg_cpg", "mixed": "leg_mixed"}
WALKERS = {"reflexive": "walker_reflexive", "CPG": "walker_cpg", "mixed": "walker_mixed"}
MODULAR = "walker_modular"
GAIT_SEEDS = (1, 2, 3)
RHYTHMIC_ONSETS = 2      # swing onsets per leg after the transient (a quarter of the walk): repeated steps
ABOLISHED = 0.1          # lesioned step frequency at most this share of the intact one
SEVERE = 0.5             # lesioned distance at most this share of the intact one
STILL_WALKS = 0.5        # without sensors, at least this share of the distance with them
ADEQUATE = 0.5           # modular distance at least this share of the from-scratch walkers'
TRANSIENT_WALKS = 5      # walks from fresh starts per walker for its time to a steady tripod
TRIPOD_TOLERANCE = 0.1   # cycles a swing onset may sit from its tripod phase (`evodyn analyze gait`'s default)
FIG_START = -0.95        # Figs. 11-12: leg started at 95% of its full backward position
# One stance stroke of the single leg: 2 L sin(range) for leg length 15 and range +-pi/6 (mjcf/leg.xml).
STROKE = 2 * 15 * math.sin(math.pi / 6)
FIRST_STAGE = 2 * STROKE  # a push and a coast, no stepping
FINAL_STAGE = 0.9        # within this share of the run's final distance
STAGE_WALKS = 3          # walks per generation's best (`evodyn analyze stages --walks`)
# What the first paper-scale look at the locomotion runs found (commit 0b6f920, before the stages were
# analysed every generation and the plan had 20 mixed walkers): the rules state the change beside it.
FIRST_LOOK = {"legs": "7 of 15 leg runs in order", "hexapods": "0 of 11 in order",
              "tripods": "1 of 11 in a tripod, 4 pronking"}


def walk(study, run, lesion=False):
    """Means over GAIT_SEEDS random starts of one walk's gait measures."""
    gaits = [study.gait(run, seed, lesion) for seed in GAIT_SEEDS]
    mean = lambda values: statistics.fmean(values) if values else None
    onsets = [statistics.fmean(leg["swing_onsets"] for leg in g["legs"].values()) for g in gaits]
    spreads = [s for s in (measures.mean_phase_spread(g) for g in gaits) if s is not None]
    tripods = [g["tripod"] for g in gaits if g["tripod"] is not None]
    in_phase = [g["in_phase_deviation"] <= g["tripod_tolerance"] for g in gaits if g["in_phase_deviation"] is not None]
    share = lambda flags: (sum(flags) / len(flags)) if flags else None
    return {"distance": mean([g["distance"] for g in gaits]), "frequency": mean([g["step_frequency"] for g in gaits]),
            "onsets": mean(onsets), "spread": mean(spreads), "tripod": share(tripods), "in_phase": share(in_phase)}


def rhythmic(w):
    return w["onsets"] >= RHYTHMIC_ONSETS


def walk_row(name, w):
    tripod = "-" if w["tripod"] is None else f"{100 * w['tripod']:.0f}%"
    return (name, number(w["distance"]), number(w["frequency"]), number(w["onsets"]),
            number(w["spread"]), tripod)


WALK_HEADER = ["walk", "distance", "step frequency", "swing onsets per leg", "phase spread", "tripod"]


def leg_traces(study, run):
    intact = study.walk_trace(run, False, FIG_START)
    lesioned = study.walk_trace(run, True, FIG_START)
    return intact, lesioned


def stage_rows(study, runs, hexapod):
    """Rows of first generations per stage by behaviour (`evodyn analyze stages`), and which runs
    show the paper's stages in order; runs without a lineage are listed apart."""
    labels = ["push", "falling", "stable", "tripod", "pronk"] if hexapod else ["push", "stepping", "fine-tuned"]
    rows, ordered, without = [], [], []
    for r in runs:
        found = study.stages(r, STAGE_WALKS)
        if found is None:
            without.append(r.name)
            continue
        ordered.append(found["in_order"])
        first = found["first"]
        rows.append((r.name, *["-" if first[label] is None else first[label] for label in labels],
                     yes_no(found["in_order"])))
    header = ["run", *[f"first generation: {label}" for label in labels], "in the paper's order"]
    return table(header, rows), ordered, without


def error_band_stages(study):
    """The earlier rule (bands of the error curve), reported beside the behavioural one."""
    ordered = []
    for e in LEGS.values():
        for r in study.runs(e):
            top = measures.model_numeric(study.repo, r.config["task.model"], "max_speed") * r.config["task.duration"]
            distance = [top - math.sqrt(row["best"]) for row in r.log]
            final = distance[-1]
            first = [next((g for g, d in enumerate(distance) if test(d)), None) for test in
                     (lambda d: d <= FIRST_STAGE, lambda d: FIRST_STAGE < d < FINAL_STAGE * final,
                      lambda d: d >= FINAL_STAGE * final)]
            ordered.append(None not in first and first[0] < first[1] < first[2])
    return decide(all(ordered), sum(ordered) >= len(ordered) / 2), ordered


def stages_finding(numbers, ordered, without, what):
    if not ordered:
        return Finding(NOT_RUN, f"no {what} run has a lineage (runs made before evodyn kept each generation's "
                                f"best): {', '.join(without)}; re-run them.", numbers, [])
    verdict = decide(all(ordered), sum(ordered) >= len(ordered) / 2)
    why = f"{sum(ordered)} of {len(ordered)} {what} runs pass through the stages in the paper's order"
    if without:
        why += f" ({len(without)} runs without a lineage not judged: {', '.join(without)})"
    return Finding(verdict, why + ".", numbers, [])


def stages(study):
    runs = [r for e in LEGS.values() for r in study.runs(e)]
    numbers, ordered, without = stage_rows(study, runs, hexapod=False)
    earlier, earlier_ordered = error_band_stages(study)
    numbers += ["", f"By behaviour: each generation's best walked {STAGE_WALKS} times from fresh starts (`evodyn "
                    "analyze stages --every 1`). The earlier rule (bands of the error curve, replaced in issue 19 before any "
                    f"run with a lineage existed): {earlier}, {sum(earlier_ordered)} of {len(earlier_ordered)} in order."]
    return stages_finding(numbers, ordered, without, "leg")


def hexapod_stages(study):
    runs = [r for e in WALKERS.values() for r in study.runs(e)]
    numbers, ordered, without = stage_rows(study, runs, hexapod=True)
    numbers += ["", "A pronk (every leg in phase in most walks) is off the paper's path; its first generation shows "
                    "when a run locked into it."]
    return stages_finding(numbers, ordered, without, "hexapod")


def reflexive_lesion(study):
    rows, held = [], []
    for r in study.runs(LEGS["reflexive"]):
        intact, lesioned = walk(study, r), walk(study, r, True)
        held.append(rhythmic(intact) and lesioned["frequency"] <= ABOLISHED * intact["frequency"])
        rows += [walk_row(f"{r.name} intact", intact), walk_row(f"{r.name} lesioned", lesioned)]
    numbers = table(WALK_HEADER, rows)
    cpg = study.runs(LEGS["CPG"])
    reflexive = study.runs(LEGS["reflexive"])[0]
    intact, lesioned = leg_traces(study, reflexive)
    panels = [figures.velocity_panel(f"(A) reflexive pattern generator {reflexive.name}",
                                     [("with sensor", intact), ("sensor removed", lesioned)])]
    if cpg:
        panels.append(figures.velocity_panel(f"(B) central pattern generator {cpg[0].name}",
                                             [("without sensor", study.walk_trace(cpg[0], False, FIG_START))]))
    figures.save(study.figure("fig11_leg_controllers.png"), panels, width=720, row_height=260)
    verdict = decide(all(held), any(held))
    why = f"the lesion abolishes rhythmic stepping in {rate_text(sum(held), len(held))} reflexive legs"
    return Finding(verdict, why + ".", numbers, ["fig11_leg_controllers.png"])


def cpg_success(study):
    runs = study.runs(LEGS["CPG"])
    walks = [walk(study, r) for r in runs]
    succeeded = sum(rhythmic(w) for w in walks)
    earlier = REPRODUCED if abs(succeeded - 0.8 * len(runs)) <= 0.5 else PARTLY if succeeded else NOT
    verdict, judged = count_lines(succeeded, len(runs), 4, 5, earlier)
    numbers = table(WALK_HEADER, [walk_row(r.name, w) for r, w in zip(runs, walks)])
    numbers += ["", f"{succeeded} of {len(runs)} CPG runs step rhythmically without a sensor."] + judged
    why = f"{succeeded} of {len(runs)} CPGs evolved (the paper: 4 of 5)"
    return Finding(verdict, why + ".", numbers, ["fig11_leg_controllers.png"])


def cpg_worse(study):
    reflexive, cpg = study.runs(LEGS["reflexive"]), study.runs(LEGS["CPG"])
    r_err = [r.result["rescored"] for r in reflexive]
    c_err = [r.result["rescored"] for r in cpg]
    verdict = decide(min(c_err) > max(r_err), statistics.fmean(c_err) > statistics.fmean(r_err))
    numbers = best_table(reflexive + cpg)
    above = sum(c > max(r_err) for c in c_err)
    why = (f"re-scored errors: CPGs {spread_text(c_err)}, reflexive {spread_text(r_err)} ({len(c_err)} and "
           f"{len(r_err)} runs); {above} of {len(c_err)} CPGs are worse than every reflexive controller")
    return Finding(verdict, why + ".", numbers, [])


def mixed_leg(study):
    rows, both, slower = [], [], []
    for r in study.runs(LEGS["mixed"]):
        intact, lesioned = walk(study, r), walk(study, r, True)
        both.append(rhythmic(intact) and rhythmic(lesioned))
        slower.append(lesioned["distance"] < intact["distance"])
        rows += [walk_row(f"{r.name} with sensor", intact), walk_row(f"{r.name} without", lesioned)]
    mixed = study.runs(LEGS["mixed"])[0]
    intact, lesioned = leg_traces(study, mixed)
    figures.save(study.figure("fig12_mixed_leg.png"),
                 [figures.velocity_panel(f"Mixed leg controller {mixed.name}",
                                         [("with sensor", intact), ("sensor removed", lesioned)])],
                 width=720, row_height=260)
    held = sum(b and s for b, s in zip(both, slower))
    verdict, judged = count_lines(held, len(both), 5, 5, decide(held == len(both), any(both)))
    why = (f"{sum(both)} of {len(both)} mixed legs step both ways; {sum(slower)} of {len(slower)} go less far "
           "without the sensor")
    return Finding(verdict, why + ".", table(WALK_HEADER, rows) + judged, ["fig12_mixed_leg.png"])


def tripod(study):
    rows, tripods, pronks = [], [], []
    for label, e in list(WALKERS.items()) + [("modular", MODULAR)]:
        for r in study.runs(e):
            w = walk(study, r)
            rows.append(walk_row(r.name, w))
            if e != MODULAR:
                tripods.append((w["tripod"] or 0) > 0.5)
                if not tripods[-1] and (w["in_phase"] or 0) > 0.5:
                    pronks.append(r.name)
    traces = [(f"{r.name}", study.walk_trace(r)) for e in list(WALKERS.values()) + [MODULAR] for r in study.runs(e)[:1]]
    panels = [figures.gait_panel(f"{name} (with its evolved sensor condition)", t, since=t["time"][-1] / 4)
              for name, t in traces]
    figures.save(study.figure("fig_walker_gaits.png"), panels, columns=2, width=1000, row_height=220)
    numbers = table(WALK_HEADER, rows) + ["", f"Tripod: the share of {len(GAIT_SEEDS)} random starts whose "
                                              "phases are within 0.1 cycle of the best-fitting tripod pattern (`evodyn analyze gait`)."]
    verdict, judged = count_lines(sum(tripods), len(tripods), 11, 11,
                                  decide(all(tripods), sum(tripods) >= len(tripods) / 2))
    numbers += judged
    why = (f"{sum(tripods)} of {len(tripods)} walkers evolved from scratch walk in a tripod gait; "
           f"{len(pronks)} of the other {len(tripods) - sum(tripods)} pronk, every leg swinging at once and falling "
           "in each swing")
    numbers += ["", f"Pronking (most starts put every leg within 0.1 cycle of one common phase): "
                    f"{', '.join(pronks) or 'none'}."]
    return Finding(verdict, why + ".", numbers, ["fig_walker_gaits.png"])


def reflexive_walker_lesion(study):
    rows, severe, ratios = [], [], []
    for r in study.runs(WALKERS["reflexive"]):
        intact, lesioned = walk(study, r), walk(study, r, True)
        ratio = lesioned["distance"] / intact["distance"] if intact["distance"] > 0 else None
        ratios.append(ratio)
        severe.append(ratio is not None and ratio <= SEVERE)
        rows += [walk_row(f"{r.name} intact", intact), walk_row(f"{r.name} sensors removed", lesioned)]
    valid = [x for x in ratios if x is not None]
    verdict = decide(all(severe), any(severe) or (valid and statistics.fmean(valid) <= SEVERE))
    why = (f"removing the sensors leaves {', '.join(f'{100 * x:.0f}%' for x in valid)} of the distance; "
           f"{rate_text(sum(severe), len(severe))} reflexive walkers keep at most {SEVERE:.0%}")
    return Finding(verdict, why + ".", table(WALK_HEADER, rows), [])


def mixed_walker(study):
    rows, held = [], []
    for r in study.runs(WALKERS["mixed"]):
        intact, lesioned = walk(study, r), walk(study, r, True)
        faster = intact["frequency"] > lesioned["frequency"]
        cleaner = None not in (intact["spread"], lesioned["spread"]) and intact["spread"] < lesioned["spread"]
        walks = intact["distance"] > 0 and lesioned["distance"] >= STILL_WALKS * intact["distance"]
        held.append((faster, cleaner, walks))
        rows += [walk_row(f"{r.name} with sensors", intact), walk_row(f"{r.name} without", lesioned)]
    first = study.runs(WALKERS["mixed"])[0]
    with_sensors, without = study.walk_trace(first), study.walk_trace(first, True)
    since = with_sensors["time"][-1] / 4
    figures.save(study.figure("fig13_mixed_walker_gait.png"),
                 [figures.gait_panel(f"(A) {first.name} with sensors", with_sensors, since),
                  figures.gait_panel(f"(B) {first.name} without sensors", without, since)],
                 width=720, row_height=220)
    statements = [(r.name, *map(yes_no, h), yes_no(all(h))) for r, h in zip(study.runs(WALKERS["mixed"]), held)]
    numbers = table(WALK_HEADER, rows) + [""]
    numbers += table(["walker", "higher step frequency with sensors", "smaller phase spread with sensors",
                      f"at least {STILL_WALKS:.0%} of the distance without", "all three"], statements)
    meets, some = sum(all(h) for h in held), any(sum(h) >= 2 for h in held)
    verdict = decide(2 * meets >= len(held) and meets > 0, some)
    numbers += ["", f"The earlier rule (all three for every mixed walker) gives: {decide(meets == len(held), some)}."]
    why = f"{rate_text(meets, len(held))} mixed walkers meet all three statements"
    return Finding(verdict, why + ".", numbers, ["fig13_mixed_walker_gait.png"])


def transient(study, run):
    """The run's median, over TRANSIENT_WALKS walks from fresh starts, of the time before its tripod is
    established; a walk that never establishes one counts as its whole length."""
    length = run.config["task.duration"]
    times = [measures.tripod_transient(t, TRIPOD_TOLERANCE) for t in study.walk_traces(run, TRANSIENT_WALKS)]
    return statistics.median(length if t is None else t for t in times), sum(t is not None for t in times)


def modular(study):
    scratch = study.runs(WALKERS["reflexive"])
    mods = study.runs(MODULAR)
    scratch_distance = statistics.fmean(walk(study, r)["distance"] for r in scratch)
    adequate = [walk(study, r)["distance"] >= ADEQUATE * scratch_distance for r in mods]
    worse = statistics.fmean(r.result["rescored"] for r in mods) > statistics.fmean(r.result["rescored"] for r in scratch)
    transients = {r.name: transient(study, r) for r in scratch + mods}
    median_of = lambda runs: statistics.median(transients[r.name][0] for r in runs)
    longer = median_of(mods) > median_of(scratch)
    holds = [all(adequate), worse, longer]
    verdict = REPRODUCED if all(holds) else PARTLY if any(holds) else NOT
    numbers = best_table(scratch + mods) + [""] + table(WALK_HEADER, [walk_row(r.name, walk(study, r))
                                                                       for r in scratch + mods])
    numbers += [""] + table(["walker", "trials", f"time to a steady tripod (median of {TRANSIENT_WALKS} walks)",
                             "walks that establish one"],
                            [(r.name, r.result["trials"], number(transients[r.name][0]),
                              f"{transients[r.name][1]} of {TRANSIENT_WALKS}") for r in scratch + mods])
    numbers += ["", f"Adequate: at least {ADEQUATE:.0%} of the from-scratch reflexive walkers' mean distance "
                    f"({number(scratch_distance)}): {sum(adequate)} of {len(adequate)}; modular worse on mean "
                    f"re-scored error: {worse}; median time to a steady tripod, modular {number(median_of(mods))} "
                    f"against from scratch {number(median_of(scratch))}: longer {longer}. A walk that never settles "
                    f"counts as its whole length; "
                    + " and ".join(f"{sum(transients[r.name][1] > 0 for r in runs)} of {len(runs)} {group} walkers"
                                   for group, runs in (("from-scratch", scratch), ("modular", mods)))
                    + " settle in at least one walk."]
    why = {REPRODUCED: "modular controllers walk adequately, but have a higher error and take longer to settle into the "
                       "tripod than walkers evolved from scratch",
           PARTLY: "only some of 'adequate', 'not as good' and 'longer transients' hold",
           NOT: "modular controllers are neither adequate, nor worse, nor slower to settle than from-scratch ones"}[verdict]
    return Finding(verdict, why + ".", numbers, ["fig_walker_gaits.png"])


CLAIMS = [
    Claim("Leg controllers pass through three evolutionary stages", SECTION,
          "In each case, leg controllers passed through three distinct stages. First, insects appeared that planted "
          "their foot, pushed the body as far forward as possible, and then stopped. Next, insects appeared that "
          "were capable of rhythmically lifting their leg and swinging it forward. However, these stepping "
          "movements were suboptimal ... In the final stage, the controllers were fine-tuned",
          f"Every generation's best genome (the lineage), each walked {STAGE_WALKS} times from fresh starts "
          "(`evodyn analyze stages --every 1`), is put in a stage by what it does: push (fewer than 2 swing onsets "
          "per leg), stepping, or fine-tuned (stepping, and at least 90% of the last generation's distance). "
          "Reproduced if every leg run (all three sensor conditions) first shows the three stages in that order; "
          "partly if at least half do; otherwise not. (By behaviour since issue 19, fixed before any run with a "
          "lineage existed; the earlier rule, bands of the error curve, is reported beside it. Every generation "
          f"since the first paper-scale look, which analysed about 50 per run and found {FIRST_LOOK['legs']}.)",
          tuple(LEGS.values()), stages),
    Claim("Hexapods pass through four evolutionary stages on the way to the tripod", SECTION,
          "In all 11 trials, the insects passed through four distinct evolutionary stages. In the first stage, "
          "insects appeared that moved forward by planting all six feet and pushing until they fell. Next, insects "
          "evolved the ability to swing their legs rhythmically in an uncoordinated fashion. These insects made "
          "regular forward progress but fell often. In the third stage, insects utilizing statically stable gaits "
          "appeared, but their coordination was still suboptimal. In the fourth and final stage, the efficiency of "
          "locomotion slowly improved.",
          f"Each from-scratch walker run's lineage as for the legs, {STAGE_WALKS} walks per "
          "generation: push (fewer than 2 swing onsets per leg), falling (steps; at least half the walks fall), "
          "stable (most walks never fall; most are not stable tripods), tripod (most walks are stable tripods: "
          "the efficient gait the runs converge on, the paper's next claim); a pronk (most walks in phase) is off this path. Reproduced if every run first shows the four stages in "
          "that order; partly if at least half do; otherwise not. (New in issue 19, fixed before any run with a "
          "lineage existed. Every generation, and 20 mixed walkers, since the first paper-scale look, which "
          f"analysed about 50 generations of each of the first 11 walkers and found {FIRST_LOOK['hexapods']}.)",
          tuple(WALKERS.values()), hexapod_stages),
    Claim("Removing the sensor of a reflexive leg controller abolishes rhythmic stepping (Fig. 11A)", SECTION,
          "Under these conditions, we found that the controller generates only a single step; this lesion has "
          "abolished the circuit's ability to lift the leg rhythmically. Similar results were obtained with the "
          "other leg control networks.",
          f"Walks from {len(GAIT_SEEDS)} random starts (`evodyn analyze gait`, with and without `--lesion`). "
          f"Reproduced if every reflexive leg steps rhythmically (at least {RHYTHMIC_ONSETS} swing onsets after "
          f"the transient) and lesioned steps at most {ABOLISHED:.0%} as often; partly if some do; otherwise not.",
          (LEGS["reflexive"],), reflexive_lesion),
    Claim("Four of five central pattern generators evolve (Fig. 11B)", SECTION,
          "In four of five experiments, central pattern generators (CPGs) were successfully evolved.",
          f"A CPG succeeded if it steps rhythmically (at least {RHYTHMIC_ONSETS} swing onsets after the transient, "
          "mean over starts). " + count_rule(4, 5, "reproduced if the number of successes rounds to 4/5 of the runs "
                                                "(within half a run); partly if any succeeds; otherwise not."),
          (LEGS["CPG"],), cpg_success),
    Claim("CPGs perform consistently worse than reflexive controllers", SECTION,
          "For this reason, the average performance of CPG leg controllers is consistently worse than the "
          "performance of those leg controllers that utilize sensory feedback.",
          "Reproduced if every CPG's re-scored error exceeds every reflexive controller's; partly if the mean does; "
          "otherwise not.", (LEGS["reflexive"], LEGS["CPG"]), cpg_worse),
    Claim("A mixed leg controller steps with and without its sensor, less efficiently without (Fig. 12)", SECTION,
          "a mixed controller performs very well with its sensor intact but is also capable of rhythmically "
          "stepping when the sensor is removed, though not as efficiently.",
          "A mixed leg holds the claim if it steps rhythmically with and without its sensor and goes less far "
          "without (the paper evolved five). " +
          count_rule(5, 5, "reproduced if every mixed leg holds it; partly if some mixed leg steps both ways; "
                           "otherwise not."), (LEGS["mixed"],), mixed_leg),
    Claim("All hexapods converge on the tripod gait", SECTION,
          "In all 11 trials, the GA converged on controllers that generated a pattern of leg movements known as the "
          "tripod gait.",
          f"A walker walks in a tripod if most of {len(GAIT_SEEDS)} random starts put every leg within 0.1 cycle "
          "of the best-fitting tripod pattern, counted over the walkers evolved from scratch (with, without and "
          "mixed sensors; 20 mixed since the first paper-scale look, which judged the first 11 walkers: "
          f"{FIRST_LOOK['tripods']}). " + count_rule(11, 11, "reproduced if every such walker walks in a tripod; "
                                                            "partly if at least half do; otherwise not."),
          tuple(WALKERS.values()), tripod),
    Claim("Removing the sensors of a reflexive walker severely degrades it", SECTION,
          "removal of the sensors from a locomotion controller evolved with access to a sensory signal resulted in "
          "severe degradation of performance, and rhythmical stepping was often abolished.",
          f"Reproduced if every reflexive walker keeps at most {SEVERE:.0%} of its distance without sensors; partly "
          "if some does or the mean share is that low; otherwise not.", (WALKERS["reflexive"],),
          reflexive_walker_lesion),
    Claim("A mixed walker steps faster and cleaner with its sensors, and still walks without (Fig. 13)", SECTION,
          "With its sensors intact, this mixed controller exhibits a higher stepping frequency and cleaner phasing "
          "than it does without its sensors. However, even without its sensors, the performance of this controller "
          "is still quite good.",
          "Three statements per mixed walker: higher step frequency with sensors; smaller mean phase spread (cleaner "
          f"phasing) with sensors; without sensors at least {STILL_WALKS:.0%} of the distance. Reproduced if all "
          "three hold for at least half of the mixed walkers (the paper's \"generally\"); partly if two hold for "
          "some; otherwise not. (Rule since issue 19, on 20 walkers, fixed before walkers 3-20 ran and after walker "
          "1's walks with and without sensors had been seen; the earlier rule, all three for every walker of the "
          "paper's two, is reported beside it.)", (WALKERS["mixed"],),
          mixed_walker),
    Claim("Modular controllers are adequate but generally not as good as those evolved from scratch", SECTION,
          "Although adequate solutions were always found, their performance was generally not as good as those "
          "locomotion controllers that were evolved from scratch. The modular locomotion controllers tended to have "
          "longer transients before the tripod gait was established and were generally less efficient.",
          f"Modular and from-scratch walkers evolve on the same trial budget (configs/walker_modular.toml and "
          f"configs/walker_reflexive.toml: 100,000 trials; the legs' own evolution comes on top). Adequate: at least "
          f"{ADEQUATE:.0%} of the mean distance of the reflexive walkers evolved from scratch. A walk's transient is "
          f"the time to the first step cycle from which every cycle is a tripod (each swing onset within "
          f"{TRIPOD_TOLERANCE} cycle of its group's phase), the whole walk if it never settles; a walker's is the "
          f"median of {TRANSIENT_WALKS} walks from fresh starts. Reproduced if every modular walker is adequate, "
          "their mean re-scored error exceeds the from-scratch walkers' and their median transient is longer; "
          "partly if some hold; otherwise not. (Transients and equal budgets since issue 19, fixed before any run "
          "with them.)", (MODULAR, WALKERS["reflexive"]), modular),
]
