"""Section 3.2's remarks on how the details of the evaluation shaped the evolved chemotactic agents,
and section 4's on population size. Each compares experiments that differ from the standard run in
one setting (reproduction/plan.py)."""
import math
import statistics

from . import figures
from .claims import Claim, Finding, NOT, NOT_RUN, PARTLY, REPRODUCED, counted, number, rate_text, table, yes_no
from .claims_chemotaxis import STANDARD, paths
from .claims_search import SOLVED
from .gnuplot import Line

SECTION = "3 Chemotaxis: the evaluation"
DURATIONS = (("chemotaxis_duration_50", 50), (STANDARD, 100), ("chemotaxis_duration_200", 200))
FAR, NEAR = "chemotaxis_far_starts", "chemotaxis_near_starts"
FEW, ENOUGH = ("chemotaxis_starts_1", "chemotaxis_starts_2"), "chemotaxis_starts_4"
SMALL_POPULATION = "chemotaxis_population_100"
STARTS = 100             # random starts each agent is judged from (`evodyn analyze behavior`)
SPEED_STARTS = 20        # replayed random starts an agent's approach speed is measured on
FAR_START = 150.0        # px from the patch: a start where the signal is weak
CLEAR_MARGIN = 0.2       # a difference of shares that counts as clear (20 points)


def approach_speed(trial, radius):
    """Path length per time unit until the first arrival within `radius` (the whole trial if none)."""
    xs, ys, ds, ts = trial["x"], trial["y"], trial["distance"], trial["time"]
    end = next((k for k, d in enumerate(ds) if d <= radius), len(ds) - 1)
    if end == 0:
        return None
    length = sum(math.hypot(xs[k + 1] - xs[k], ys[k + 1] - ys[k]) for k in range(end))
    return length / (ts[end] - ts[0])


def median_speed(study, run):
    trials = paths(study, run, "speed", random_starts=SPEED_STARTS)
    speeds = [s for s in (approach_speed(t, run.config["task.success_radius"]) for t in trials) if s is not None]
    return statistics.median(speeds) if speeds else None


def evaluation_time(study):
    medians, rows, groups = {}, [], []
    for name, duration in DURATIONS:
        speeds = [median_speed(study, r) for r in study.runs(name)]
        speeds = [s for s in speeds if s is not None]
        medians[duration] = statistics.median(speeds) if speeds else None
        rows.append((f"T = {duration} ({name})", ", ".join(number(s) for s in speeds), number(medians[duration])))
        groups.append((f"T = {duration}", speeds))
    figures.save(study.figure("evaluation_time_speed.png"),
                 [figures.strip_panel("Approach speed of agents evolved on evaluations of length T",
                                      "median approach speed (px per time unit)", groups)], width=560, row_height=380)
    numbers = table(["evaluation", f"each agent's median approach speed (px per time unit, {SPEED_STARTS} random starts)",
                     "median over agents"], rows)
    short, standard, long_ = (medians[d] for _, d in DURATIONS)
    if None in (short, standard, long_):
        return Finding(NOT, "some evolved agent never moved.", numbers, ["evaluation_time_speed.png"])
    verdict = REPRODUCED if short > standard > long_ else PARTLY if short > long_ else NOT
    why = {REPRODUCED: "agents evolved on shorter evaluations approach the patch faster, at every step of T",
           PARTLY: "agents evolved on the shortest evaluation are faster than on the longest, but not in order",
           NOT: "shorter evaluations did not evolve faster agents"}[verdict]
    why += (f": median approach speeds {', '.join(number(medians[d]) for _, d in DURATIONS)} at T = "
            f"{', '.join(str(d) for _, d in DURATIONS)} ({', '.join(str(len(v)) for _, v in groups)} agents)")
    return Finding(verdict, why + ".", numbers, ["evaluation_time_speed.png"])


def far_success(behavior):
    far = [t for t in behavior["trials"] if math.hypot(t["start"][0], t["start"][1]) >= FAR_START]
    return sum(t["success"] for t in far) / len(far) if far else None, len(far)


def far_starts(study):
    shares, rows, groups = {}, [], []
    for name, label in ((FAR, "evaluated far"), (NEAR, "evaluated near")):
        values = []
        for r in study.runs(name):
            share, count = far_success(study.behavior(r, STARTS))
            values.append(share)
            rows.append((name, r.name, f"{100 * share:.0f}% of {count}",
                         f"{100 * study.behavior(r, STARTS)['success_fraction']:.0f}%"))
        shares[name] = statistics.median(values)
        groups.append((label, [100 * v for v in values]))
    figures.save(study.figure("evaluation_far_starts.png"),
                 [figures.strip_panel(f"Patch found from random starts at least {FAR_START:.0f} px away",
                                      "share of those starts (%)", groups)], width=480, row_height=380)
    numbers = table(["evaluated from", "agent", f"finds the patch from starts at least {FAR_START:.0f} px away",
                     f"from all {STARTS} random starts"], rows)
    gap = shares[FAR] - shares[NEAR]
    numbers += ["", f"Median share found from far starts: far-evaluated {100 * shares[FAR]:.0f}%, "
                    f"near-evaluated {100 * shares[NEAR]:.0f}%."]
    verdict = REPRODUCED if gap >= CLEAR_MARGIN else PARTLY if gap > 0 else NOT
    why = {REPRODUCED: "agents evaluated from far starts find the patch from weak-signal starts clearly more often",
           PARTLY: "agents evaluated from far starts find it from weak-signal starts more often, but not clearly",
           NOT: "agents evaluated from near starts are as sensitive to weak signals, or more"}[verdict]
    why += (f": medians {100 * shares[FAR]:.0f}% against {100 * shares[NEAR]:.0f}% of the far starts "
            f"({len(study.runs(FAR))} and {len(study.runs(NEAR))} agents)")
    return Finding(verdict, why + ".", numbers, ["evaluation_far_starts.png"])


def passing_by(behavior):
    """Share of the arrivals at T that have left the patch by 2T (None without arrivals)."""
    arrived = [t for t in behavior["trials"] if t["success"]]
    return sum(not t["remains"] for t in arrived) / len(arrived) if arrived else None


def few_starts(study):
    solve, passes, rows = {}, {}, []
    for name in (*FEW, ENOUGH):
        solved, passed = [], []
        for r in study.runs(name):
            b = study.behavior(r, STARTS)
            solved.append(b["success_fraction"])
            passed.append(passing_by(b))
            rows.append((name, r.name, f"{100 * solved[-1]:.0f}%", "-" if passed[-1] is None else f"{100 * passed[-1]:.0f}%"))
        solve[name], passes[name] = solved, [v for v in passed if v is not None]
    labels = [(name, counted(int(name.rsplit("_", 1)[1]), "point")) for name in (*FEW, ENOUGH)]
    figures.save(study.figure("evaluation_few_starts.png"),
                 [figures.strip_panel("The general problem", f"patch found from {STARTS} random starts (%)",
                                      [(label, [100 * v for v in solve[name]]) for name, label in labels]),
                  figures.strip_panel("Passing by", "arrivals at T gone by 2T (%)",
                                      [(label, [100 * v for v in passes[name]]) for name, label in labels])],
                 columns=2, width=900, row_height=380)
    numbers = table(["evaluation points", "agent", f"finds the patch (of {STARTS} random starts)",
                     "arrivals at T gone by 2T"], rows)
    median = lambda values: statistics.median(values) if values else None
    percent = lambda value: "-" if value is None else f"{100 * value:.0f}%"
    few_solve, enough_solve = median([v for n in FEW for v in solve[n]]), median(solve[ENOUGH])
    few_pass, enough_pass = median([v for n in FEW for v in passes[n]]), median(passes[ENOUGH])
    numbers += ["", f"Medians: agents evaluated on 1-2 points find the patch from {percent(few_solve)} of random starts "
                    f"and {percent(few_pass)} of their arrivals leave by 2T; on 4 points, {percent(enough_solve)} "
                    f"and {percent(enough_pass)} (- : no arrivals)."]
    general = enough_solve - few_solve >= CLEAR_MARGIN
    pass_by = few_pass is not None and enough_pass is not None and few_pass > enough_pass
    verdict = REPRODUCED if general and pass_by else PARTLY if general or pass_by else NOT
    why = {REPRODUCED: "agents evaluated on fewer than three points solve the general problem clearly less often and pass by more",
           PARTLY: "only one of the two holds: fewer points solve less often, or pass by more",
           NOT: "agents evaluated on fewer than three points neither solve the general problem clearly less often nor "
                "pass by more than on four"}[verdict]
    why += (f": medians {percent(few_solve)} against {percent(enough_solve)} of random starts found, "
            f"{percent(few_pass)} against {percent(enough_pass)} of arrivals gone by 2T "
            f"({sum(len(solve[n]) for n in FEW)} and {len(solve[ENOUGH])} agents)")
    return Finding(verdict, why + ".", numbers, ["evaluation_few_starts.png"])


def solved(run):
    return run.result["rescored"] <= SOLVED


def premature(run):
    """Stopped on convergence before the budget, at a nonsolution."""
    return "converged" in run.result["stop_reason"] and not solved(run)


def population_size(study):
    arms = ((SMALL_POPULATION, study.runs(SMALL_POPULATION)), (STANDARD, study.runs(STANDARD)))
    sizes = {name: {r.config["ga.population_size"] for r in runs} for name, runs in arms}
    rows = [(name, r.name, r.config["ga.population_size"], r.result["generations"], r.result["stop_reason"],
             number(r.result["rescored"]), yes_no(premature(r))) for name, runs in arms for r in runs]
    numbers = table(["experiment", "run", "population", "generations", "stop", "best re-scored", "converged prematurely"],
                    rows)
    panel = figures.strip_panel(f"Best re-scored error per run (a solution below the line at {SOLVED:,})", "error (px²)",
                                [(f"population {sorted(sizes[name])[0]}", [r.result["rescored"] for r in runs])
                                 for name, runs in arms], logy=True)
    panel.lines.append(Line([-0.5, len(arms) - 0.5], [SOLVED, SOLVED], "", "#000000", 1.0))
    figures.save(study.figure("population_convergence.png"), [panel], width=480, row_height=380)
    if sizes[SMALL_POPULATION] == sizes[STANDARD]:
        return Finding(NOT_RUN, f"both arms have population {', '.join(map(str, sizes[STANDARD]))} at this scale.", numbers,
                       ["population_convergence.png"])
    count = {name: sum(map(premature, runs)) for name, runs in arms}
    share = {name: count[name] / len(runs) for name, runs in arms}
    unsolved = {name: sum(not solved(r) for r in runs) for name, runs in arms}
    numbers += ["", f"Premature convergence: {rate_text(count[SMALL_POPULATION], len(arms[0][1]))} of the population-100 "
                    f"runs, {rate_text(count[STANDARD], len(arms[1][1]))} of the population-500 runs. Ending at a "
                    f"nonsolution however the run stopped (not part of the rule): {unsolved[SMALL_POPULATION]} of "
                    f"{len(arms[0][1])} and {unsolved[STANDARD]} of {len(arms[1][1])}."]
    more_common = share[SMALL_POPULATION] > share[STANDARD]
    small_solves = any(map(solved, study.runs(SMALL_POPULATION)))
    verdict = REPRODUCED if more_common and small_solves else PARTLY if more_common or small_solves else NOT
    convergence = ("population 100 converges prematurely more often than 500" if more_common
                   else "population 100 converges prematurely no more often than 500")
    solution = "some population-100 run solves the task" if small_solves else "no population-100 run solves the task"
    held, failed = (convergence, solution) if more_common else (solution, convergence)
    why = f"{held}, but {failed}" if verdict == PARTLY else f"{convergence}, and {solution}"
    why += (f": premature in {rate_text(count[SMALL_POPULATION], len(arms[0][1]))} runs at population 100, "
            f"{rate_text(count[STANDARD], len(arms[1][1]))} at 500")
    return Finding(verdict, why + ".", numbers, ["population_convergence.png"])


CLAIMS = [
    Claim("Shorter evaluations evolve faster agents", SECTION,
          "the length of time that agents were allowed to move before their distance from the patch was evaluated "
          "could affect the speed of movement of the resulting solutions. Shorter evaluations tended to evolve agents "
          "that moved much more quickly than those that were allowed a longer period of time",
          f"Each agent's approach speed is its median, over {SPEED_STARTS} random starts, of path length per time unit "
          "until it first comes within the success radius. Reproduced if the median over agents falls as T grows "
          "(50, 100, 200); partly if T = 50 is faster than T = 200 only; otherwise not.",
          tuple(name for name, _ in DURATIONS), evaluation_time),
    Claim("Far evaluation points evolve agents more sensitive to weak signals", SECTION,
          "evaluating an agent's performance using points at greater distances from the patch tended to evolve agents "
          "that were more sensitive to weak signals than using nearby points as the basis for evaluation",
          f"Agents evolved from eight far starts (0.85 of the half-diagonal) against eight near ones (0.3), each "
          f"judged by the share of its {STARTS} random starts at least {FAR_START:.0f} px from the patch (where the "
          f"signal is weak) from which it finds the patch. Reproduced if the far-evaluated agents' median share is at "
          f"least {100 * CLEAR_MARGIN:.0f} points higher; partly if higher; otherwise not.",
          (FAR, NEAR), far_starts),
    Claim("Fewer than three evaluation points evolve agents that only pass by the patch", SECTION,
          "averaging fewer than three evaluation points tended to produce agents that only passed by the patch at the "
          "time of evaluation when started from the given evaluation points, rather than solving the general problem "
          "of chemotaxis",
          f"Agents evolved on 1, 2 and 4 far starts with T fixed, each judged from {STARTS} random starts: the share "
          "found (the general problem) and the share of its arrivals at T gone by 2T (passing by). Reproduced if the "
          f"1-2-point agents' median share found is at least {100 * CLEAR_MARGIN:.0f} points below the 4-point "
          "agents' and their median share gone by 2T is higher; partly if one holds; otherwise not.",
          (*FEW, ENOUGH), few_starts),
    Claim("Premature convergence is more common at population 100 than at 500", "4 An examination of the GA search",
          "Though successful chemotaxis controllers could be evolved with populations as small as 100, premature "
          "convergence to nonsolutions was much more common than at larger population sizes.",
          f"A run converged prematurely when it stopped on convergence before its trial budget at a nonsolution (a "
          f"re-scored best above {SOLVED:,}, the search claims' bar). Reproduced if a larger share of the "
          "population-100 runs (same trial budget) do so than of the standard population-500 runs and some "
          "population-100 run solves the task; partly if one of the two holds; otherwise not.",
          (SMALL_POPULATION, STANDARD), population_size),
]
