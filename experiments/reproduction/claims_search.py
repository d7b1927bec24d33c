"""Section 4, Figs. 4-8: the GA search against random sampling and single operators."""
from . import figures, measures
from .claims import (Claim, Finding, PARTLY, REPRODUCED, NOT, best_table, count_lines, count_rule, counted, decide,
                     number, rate_text, spread_text, table)

SECTION = "4 An examination of the GA search"
STANDARD, RANDOM, SELECTION, CROSSOVER = ("chemotaxis_standard", "chemotaxis_random", "chemotaxis_selection",
                                          "chemotaxis_crossover")
MUTATIONS = {"0.0002": "chemotaxis_mutation_0.0002", "0.008": "chemotaxis_mutation_0.008",
             "0.08": "chemotaxis_mutation_0.08"}
PLATEAU_BAND = (10_000, 40_000)
PLATEAU_GENERATIONS = 5
FINAL_AVERAGE = 3_000
GOOD_BEST = 150
SOLVED = 1_000          # a re-scored error at most this: the run found a solution
RANDOM_AVERAGE = (50_000, 80_000)
RANDOM_BEST = (700, 2_000)
RESEMBLES = 0.3         # decades of RMS difference between two mean-error curves


def mean_curve(study, experiment, key="mean"):
    """The geometric mean over an experiment's runs of a log column per generation: the population
    average ("mean") or the best so far ("best_ever")."""
    return measures.mean_curve([measures.column(r.log, key) for r in study.runs(experiment)])


def curve_figure(study, experiment, name, title):
    runs = [(f"seed {r.seed}", r.log) for r in study.runs(experiment)]
    figures.fitness_figure(study.figure(name), title, runs)
    return name


def standard_plateaus(study, standard=STANDARD, prefix=""):
    rows, plateau_ok, final_ok = [], [], []
    for r in study.runs(standard):
        means = measures.column(r.log, "mean")
        in_band = sum(PLATEAU_BAND[0] <= m <= PLATEAU_BAND[1] for m in means)
        final = sum(means[-5:]) / len(means[-5:])
        plateau_ok.append(in_band >= PLATEAU_GENERATIONS)
        final_ok.append(final <= FINAL_AVERAGE)
        rows.append((r.name, number(means[0]), in_band, number(min(means)), number(final)))
    numbers = table(["run", "average, generation 0", "generations with average in 10,000-40,000",
                     "lowest average", "average, last 5 generations"], rows)
    fig = curve_figure(study, standard, f"{prefix}fig4_standard_ga.png", "Standard GA")
    verdict = decide(all(plateau_ok) and all(final_ok), any(final_ok))
    why = (f"{rate_text(sum(plateau_ok), len(rows))} runs linger near 20,000 for {PLATEAU_GENERATIONS} generations "
           f"or more; {sum(final_ok)} of {len(rows)} end with their average near 1,000")
    return Finding(verdict, why + ".", numbers, [fig])


def standard_best(study, standard=STANDARD, prefix=""):
    runs = study.runs(standard)
    rescored = [r.result["rescored"] for r in runs]
    selected = [r.result["selected"] for r in runs]
    verdict = decide(all(v <= GOOD_BEST for v in rescored),
                     all(v <= GOOD_BEST for v in selected) or any(v <= GOOD_BEST for v in rescored))
    why = (f"{rate_text(sum(v <= GOOD_BEST for v in rescored), len(runs))} runs' bests are at most {GOOD_BEST} "
           f"re-scored over fresh draws ({spread_text(rescored)}), {sum(v <= GOOD_BEST for v in selected)} of "
           f"{len(runs)} as the selected single draws")
    numbers = best_table(runs)
    return Finding(verdict, why + ".", numbers, [f"{prefix}fig4_standard_ga.png"])


def random_sampling(study, random=RANDOM, prefix=""):
    runs = study.runs(random)
    averages = [sum(measures.column(r.log, "mean")) / len(r.log) for r in runs]
    at = [min(15_000, r.log[-1]["trials"]) for r in runs]
    best = [measures.value_at_trials(r.log, "best_ever", t) for r, t in zip(runs, at)]
    average_ok = [RANDOM_AVERAGE[0] <= a <= RANDOM_AVERAGE[1] for a in averages]
    best_ok = [RANDOM_BEST[0] <= b <= RANDOM_BEST[1] for b in best]
    verdict = decide(all(average_ok) and all(best_ok), any(average_ok) or any(best_ok))
    numbers = table(["run", "average over all groups", "samples", "best so far at that point"],
                    [(r.name, number(a), t, number(b)) for r, a, t, b in zip(runs, averages, at, best)])
    numbers += ["", "(The best so far is a single draw: the luckiest of many noisy evaluations.)"]
    fig = curve_figure(study, random, f"{prefix}fig5_random_sampling.png", "Random sampling")
    why = {REPRODUCED: "the space's average error and random sampling's best both match",
           PARTLY: "one of the two numbers matches",
           NOT: "neither the average nor the best matches"}[verdict]
    why += (f": average {spread_text(averages)}, best {spread_text(best)} after {spread_text(at)} samples "
            f"({counted(len(runs), 'run')})")
    return Finding(verdict, why + ".", numbers, [fig])


def ga_beats_random(study):
    random_runs = study.runs(RANDOM)
    random_rescored = min(r.result["rescored"] for r in random_runs)
    random_selected = min(r.result["selected"] for r in random_runs)
    ga = study.runs(STANDARD)
    rescored_ok = [r.result["rescored"] <= random_rescored / 10 for r in ga]
    selected_ok = [r.result["selected"] <= random_selected / 10 for r in ga]
    verdict = decide(all(rescored_ok), all(selected_ok) or any(rescored_ok))
    rows = [(r.name, number(r.result["selected"]), number(random_selected / r.result["selected"]),
             number(r.result["rescored"]), number(random_rescored / r.result["rescored"])) for r in ga]
    numbers = table(["standard GA run", "best (selected)", "random's selected / GA's", "best re-scored",
                     "random's re-scored / GA's"], rows)
    numbers += ["", f"Random sampling's best: selected {number(random_selected)}, re-scored {number(random_rescored)}."]
    why = (f"{rate_text(sum(rescored_ok), len(ga))} GA runs' re-scored bests are at least ten times better than "
           f"random sampling's, {sum(selected_ok)} of {len(ga)} as the selected single draws")
    return Finding(verdict, why + ".", numbers, ["fig4_standard_ga.png", "fig5_random_sampling.png"])


def selection_only(study):
    standard = mean_curve(study, STANDARD)
    rows, quick, similar = [], [], []
    standard_generations = min(r.result["generations"] for r in study.runs(STANDARD))
    for r in study.runs(SELECTION):
        means, bias = measures.column(r.log, "mean"), measures.column(r.log, "bias")
        converged_at = next((g for g, b in enumerate(bias) if b >= 0.95), None)
        distance = measures.log_curve_distance(means, standard[:len(means)])
        quick.append(converged_at is not None and converged_at <= standard_generations / 2)
        similar.append(distance <= RESEMBLES)
        rows.append((r.name, converged_at if converged_at is not None else "never", r.result["stop_reason"],
                     number(means[-1]), f"{distance:.2f}"))
    numbers = table(["run", "generation with bias >= 0.95", "stop", "final average",
                     "RMS distance to standard GA's average (decades, same generations)"], rows)
    numbers += ["", f"The standard GA ran {standard_generations} generations."]
    fig = curve_figure(study, SELECTION, "fig6_selection_only.png", "Selection only")
    verdict = decide(all(quick) and all(similar), any(quick) or any(similar))
    why = {REPRODUCED: "selection alone converges within half the standard GA's generations, along the GA's early curve",
           PARTLY: "only one of quick convergence and resemblance to the GA's early curve holds",
           NOT: "selection alone neither converged quickly nor followed the GA's early curve"}[verdict]
    return Finding(verdict, why + ".", numbers, [fig])


def crossover_success(study):
    runs = study.runs(CROSSOVER)
    solved = [r.result["rescored"] <= SOLVED for r in runs]
    count = sum(solved)
    earlier = REPRODUCED if 0 < count < len(runs) else PARTLY if count == len(runs) else NOT
    verdict, judged = count_lines(count, len(runs), 2, 3, earlier)
    numbers = best_table(runs) + ["", f"{count} of {len(runs)} runs solved the task (re-scored best <= {SOLVED:,})."]
    numbers += judged
    fig = curve_figure(study, CROSSOVER, "fig7_crossover_only.png", "Crossover only")
    why = {REPRODUCED: f"{count} of {len(runs)} crossover-only runs find a solution, consistent with the paper's two of three",
           PARTLY: f"{count} of {len(runs)} crossover-only runs find a solution, fewer than the paper's two of three allow",
           NOT: "no crossover-only run found a solution"}[verdict]
    return Finding(verdict, why + ".", numbers, [fig])


def crossover_most_similar(study):
    standard = mean_curve(study, STANDARD)
    modes = {"random sampling": RANDOM, "selection only": SELECTION, "crossover only": CROSSOVER}
    modes.update({f"mutation only {rate}": e for rate, e in MUTATIONS.items()})
    distances = {label: measures.log_curve_distance(mean_curve(study, e), standard)
                 for label, e in modes.items() if study.runs(e)}
    ranking = sorted(distances, key=distances.get)
    place = ranking.index("crossover only")
    verdict = REPRODUCED if place == 0 else PARTLY if place == 1 else NOT
    numbers = table(["search", "RMS distance of its average curve to the standard GA's (decades)"],
                    [(label, f"{distances[label]:.2f}") for label in ranking])
    why = f"crossover only is the {['closest', 'second closest'][place] if place < 2 else f'number {place + 1}'} " \
          f"of {len(ranking)} searches to the standard GA's curve"
    return Finding(verdict, why + ".", numbers, ["fig7_crossover_only.png"])


def mutation_rates(study):
    d = measures.log_curve_distance
    # "Behaves like" compares both the population average and the best so far: a search can keep a
    # random-looking population while its best improves as a good search's does.
    curves = {key: ({rate: mean_curve(study, e, key) for rate, e in MUTATIONS.items()},
                    mean_curve(study, SELECTION, key), mean_curve(study, RANDOM, key)) for key in ("mean", "best_ever")}

    def closer(rate, target):
        return all((d(c[rate], random) < d(c[rate], selection)) == (target == "random")
                   for c, selection, random in curves.values())

    low_like_selection = closer("0.0002", "selection")
    high_like_random = closer("0.08", "random")
    # The metric must tell a good search from random sampling: the searching rate's best-so-far curve
    # must lie farther from random sampling's than 0.08's does.
    best, _, random_best = curves["best_ever"]
    discriminates = d(best["0.008"], random_best) > d(best["0.08"], random_best)
    rescored = {rate: min(r.result["rescored"] for r in study.runs(e)) for rate, e in MUTATIONS.items()}
    middle_effective = rescored["0.008"] <= SOLVED and rescored["0.008"] == min(rescored.values())
    held = [low_like_selection, high_like_random and discriminates, middle_effective]
    verdict = REPRODUCED if all(held) else PARTLY if sum(held) >= 2 else NOT
    average, selection_average, random_average = curves["mean"]
    earlier_held = [d(average["0.0002"], selection_average) < d(average["0.0002"], random_average),
                    d(average["0.08"], random_average) < d(average["0.08"], selection_average), middle_effective]
    earlier = REPRODUCED if all(earlier_held) else PARTLY if sum(earlier_held) >= 2 else NOT
    rows = [(rate, *(f"{d(c[rate], s):.2f} / {d(c[rate], r):.2f}" for c, s, r in curves.values()),
             number(rescored[rate])) for rate in MUTATIONS]
    numbers = table(["mutation rate", "average curve: distance to selection only / to random sampling",
                     "best-so-far curve: distance to selection only / to random sampling", "best re-scored"], rows)
    numbers += ["", f"0.0002 closer to selection only on both curves: {low_like_selection}; 0.08 closer to random "
                    f"sampling on both: {high_like_random}; the best-so-far distance tells the searching 0.008 "
                    f"from random sampling better than 0.08: {discriminates}; 0.008 solves (<= {SOLVED:,}) and is "
                    f"best of the three: {middle_effective}.",
                "", f"The earlier rule (average curves only, replaced in issue 19 after these runs were seen): {earlier}."]
    runs = [(f"mu {rate}, seed {r.seed}", r.log) for rate, e in MUTATIONS.items() for r in study.runs(e)]
    figures.fitness_figure(study.figure("fig8_mutation_only.png"), "Mutation only", runs)
    why = f"{sum(held)} of the three statements hold"
    return Finding(verdict, why + ".", numbers, ["fig8_mutation_only.png"])


CLAIMS = [
    Claim("Standard GA: the population average falls to a plateau near 20,000, then near 1,000", SECTION,
          "all three plots are very similar, consisting of an initial drop that levels off near 20,000, followed by "
          "a subsequent drop and leveling off near 1000 as the population begins to converge.",
          f"Reproduced if every standard run spends at least {PLATEAU_GENERATIONS} generations with its average in "
          f"10,000-40,000 and its average over the last 5 generations is at most {FINAL_AVERAGE:,}; partly if some "
          "run meets the last condition; otherwise not.", (STANDARD,), standard_plateaus),
    Claim("Standard GA: the best individual has an error of about 100 or less", SECTION,
          "In all three cases, the best solution found had an error of approximately 100 or less, implying that, on "
          "average, these agents are found within 10 pixels of the center of the food patch",
          f"Reproduced if every run's best, re-scored over fresh draws, is at most {GOOD_BEST}; partly if every "
          "selected (single-draw) best is, or some re-scored best is; otherwise not.", (STANDARD,), standard_best),
    Claim("Random sampling: average about 65,000; best slightly over 1,000 after some 15,000 samples", SECTION,
          "The performance of the best individual found so far does improve with time, eventually reaching a value "
          "of slightly more than 1000 after some 15,000 samples have been taken ... the average solution appears to "
          "have a performance of approximately 65,000",
          "Reproduced if the average error over all groups lies in 50,000-80,000 and the best so far after 15,000 "
          "samples (or at the end, if fewer were drawn) lies in 700-2,000; partly if one holds; otherwise not.",
          (RANDOM,), random_sampling),
    Claim("The GA's solutions are more than an order of magnitude better than random sampling's", SECTION,
          "the performance of this solution is still more than an order of magnitude worse than the solutions "
          "found by the GA.",
          "Reproduced if every standard run's re-scored best is at most 1/10 of random sampling's re-scored best; "
          "partly if that holds for the selected single draws, or for some runs; otherwise not.",
          (STANDARD, RANDOM), ga_beats_random),
    Claim("Selection only converges quickly, like the GA's initial portion", SECTION,
          "Since no new individuals are being generated after the initially random population, selection quickly "
          "converges. Interestingly, the shape of the average population performance curve for a selection-only "
          "search is very similar to the initial portion of the average population performance curve for the "
          "standard GA",
          "Reproduced if selection only reaches a bias of 0.95 within half the standard GA's generations and its "
          f"average curve is within {RESEMBLES} decades (RMS) of the standard GA's over the same generations; "
          "partly if one holds; otherwise not.", (SELECTION, STANDARD), selection_only),
    Claim("Crossover only: two of three runs succeed", SECTION,
          "Two of three runs evolved solutions, whereas the third prematurely converged to a nonsolution (Figure 7).",
          f"A run succeeds if its re-scored best is at most {SOLVED:,}. " +
          count_rule(2, 3, "reproduced if some but not all runs succeed; partly if all do; not if none does."),
          (CROSSOVER,), crossover_success),
    Claim("Crossover only is the most similar to the standard GA", SECTION,
          "Of all the experiments described in this section, these are the most similar to the average population "
          "performance and best individual performance curves exhibited by the standard GA",
          "Distance: RMS difference, in decades, of the runs' geometric-mean average-error curves (a run that "
          "stopped early keeps its last value). Reproduced if crossover only is the closest search to the standard "
          "GA; partly if second closest; otherwise not.", (CROSSOVER, STANDARD), crossover_most_similar),
    Claim("Mutation only: 0.0002 behaves like selection only, 0.08 like random sampling, 0.008 searches well",
          SECTION,
          "When the default mutation rate for GAucsd is used (... 0.0002 per bit), mutation is indeed a very poor "
          "search mechanism. Its performance is very similar to that seen using only selection ... using a much "
          "larger mutation rate (0.08) results in behavior that is similar to simple random sampling ... an "
          "intermediate mutation rate (0.008) produces a very effective search.",
          "Three statements, each curve the geometric mean over runs, compared by RMS distance in decades: "
          "0.0002's average and best-so-far curves are both closer to selection only's than to random "
          "sampling's; 0.08's are both closer to random sampling's, and 0.008's best-so-far curve lies farther "
          "from random sampling's than 0.08's does (the distance tells a search from random sampling); 0.008's "
          f"re-scored best is at most {SOLVED:,} and the lowest of the three. Reproduced if all three hold; partly "
          "if two; otherwise not. (Best-so-far curves since issue 19, chosen after the runs were seen; the earlier "
          "rule, average curves only, is reported beside it.)",
          tuple(MUTATIONS.values()) + (SELECTION, RANDOM), mutation_rates),
]
