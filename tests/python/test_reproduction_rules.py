"""The reproduction report's rule for counts out of n (experiments/reproduction/claims.py)."""
import sys

import pytest

from conftest import SOURCE

sys.path.insert(0, str(SOURCE / "experiments"))
from reproduction.claims import NOT, PARTLY, REPRODUCED, count_verdict, fisher_exact_p, rate_interval  # noqa: E402


def test_fisher_matches_the_hypergeometric_tails():
    # 5 of 11 against 11 of 11: two tables as extreme, each C(11,5) / C(22,16).
    assert fisher_exact_p(5, 11, 11, 11) == pytest.approx(2 * 462 / 74613)
    assert fisher_exact_p(5, 5, 4, 5) == 1.0
    assert fisher_exact_p(0, 10, 10, 10) == pytest.approx(2 / 184756)
    assert fisher_exact_p(3, 7, 4, 9) == pytest.approx(fisher_exact_p(4, 9, 3, 7))


def test_counts_are_judged_by_consistency_not_equality():
    assert count_verdict(5, 5, 4, 5)[0] == REPRODUCED    # "four of five" does not forbid five
    assert count_verdict(9, 11, 11, 11)[0] == REPRODUCED
    assert count_verdict(5, 11, 11, 11)[0] == PARTLY
    assert count_verdict(0, 11, 11, 11)[0] == NOT
    assert count_verdict(0, 3, 2, 3) == (NOT, pytest.approx(0.4))  # consistent, but nothing succeeded


def test_rate_intervals_are_the_exact_binomial_ones():
    # Clopper-Pearson ends have closed forms at the edges: 0 of n tops out at 1 - (alpha/2)^(1/n).
    assert rate_interval(0, 10) == (0.0, pytest.approx(1 - 0.025 ** (1 / 10), abs=1e-9))
    assert rate_interval(10, 10) == (pytest.approx(0.025 ** (1 / 10), abs=1e-9), 1.0)
    low, high = rate_interval(5, 11)  # tabulated: 0.1675 to 0.7662
    assert low == pytest.approx(0.16749, abs=1e-4) and high == pytest.approx(0.76621, abs=1e-4)
    low, high = rate_interval(1, 2)
    assert low == pytest.approx(1 - high, abs=1e-9)  # symmetric about a half


class StagesStudy:
    """A study whose runs' `analyze stages` answers are given: None for a run without a lineage."""

    def __init__(self, answers):
        self.answers = answers

    def runs(self, experiment):
        return [run for run in self.answers if run.experiment == experiment]

    def stages(self, run, walks):
        return self.answers[run]


class StagesRun:
    def __init__(self, experiment, name):
        self.experiment, self.name = experiment, name


def stages_answer(in_order, **first):
    labels = ("push", "falling", "stable", "tripod", "pronk")
    return {"in_order": in_order, "first": {label: first.get(label) for label in labels}}


def test_hexapod_stages_count_runs_in_the_papers_order_and_set_aside_runs_without_a_lineage():
    from reproduction.claims import NOT_RUN
    from reproduction.claims_locomotion import WALKERS, hexapod_stages
    walker = WALKERS["reflexive"]
    ordered = StagesRun(walker, "ordered")
    pronk = StagesRun(walker, "pronk")
    old = StagesRun(walker, "old")
    answers = {ordered: stages_answer(True, push=0, falling=3, stable=9, tripod=20),
               pronk: stages_answer(False, push=0, falling=2, pronk=5), old: None}
    finding = hexapod_stages(StagesStudy(answers))
    assert finding.verdict == PARTLY  # one of the two judged runs
    assert "1 of 2 hexapod runs" in finding.why and "old" in finding.why
    assert any("| pronk | 0 | 2 | - | - | 5 | no |" in line for line in finding.numbers)
    assert hexapod_stages(StagesStudy({ordered: answers[ordered]})).verdict == REPRODUCED
    assert hexapod_stages(StagesStudy({pronk: answers[pronk]})).verdict == NOT
    assert hexapod_stages(StagesStudy({old: None})).verdict == NOT_RUN


def test_the_report_says_where_the_literal_model_fares_better():
    from reproduction.claims import Claim, Finding, NOT_RUN
    from reproduction.report import literal_lines

    def claim(title, twin_of=None):
        return Claim(title, "s", "q", "r", (), None, twin_of)

    assessed = [(claim("klinotaxis"), Finding(NOT, "")), (claim("plateaus"), Finding(PARTLY, "")),
                (claim("random"), Finding(REPRODUCED, "")),
                (claim("klinotaxis (literal)", "klinotaxis"), Finding(PARTLY, "")),
                (claim("plateaus (literal)", "plateaus"), Finding(PARTLY, "")),
                (claim("random (literal)", "random"), Finding(NOT_RUN, ""))]
    [line, _] = literal_lines(assessed)
    assert "claim 4 (partly) against claim 1 (not reproduced)" in line
    assert "claim 5" not in line and "claim 6" not in line  # equal verdicts, and a twin not run
    assessed[3] = (assessed[3][0], Finding(NOT, ""))
    assert "fares no better" in literal_lines(assessed)[0] and "2 claims" in literal_lines(assessed)[0]


def synthetic_walk(phase_of, period=5.0, duration=60.0, dt=0.1):
    """foot_down_<leg> columns of a walk whose legs swing for a fifth of each cycle at the phase
    phase_of(leg, time) gives."""
    from reproduction.measures import TRIPOD_GROUPS
    legs = sorted(set().union(*TRIPOD_GROUPS))
    time = [round(k * dt, 6) for k in range(int(duration / dt) + 1)]
    trace = {"time": time}
    for leg in legs:
        trace[f"foot_down_{leg}"] = [0.0 if ((t / period - phase_of(leg, t)) % 1.0) < 0.2 else 1.0 for t in time]
    return trace


def test_the_tripod_transient_is_when_every_later_cycle_is_a_tripod():
    from reproduction.measures import TRIPOD_GROUPS, tripod_transient
    tripod = lambda leg, t: 0.0 if leg in TRIPOD_GROUPS[0] else 0.5
    # A tripod from the start: settled at the first complete L1 cycle (its first swing onset, t = 5).
    assert tripod_transient(synthetic_walk(tripod), 0.1) == pytest.approx(5.0, abs=0.11)
    # In phase (a pronk) until t = 30, then a tripod: settled at the first L1 cycle after 30.
    late = lambda leg, t: tripod(leg, t) if t >= 30 else 0.0
    assert tripod_transient(synthetic_walk(late), 0.1) == pytest.approx(30.0, abs=0.11)
    # A pronk never settles into a tripod.
    assert tripod_transient(synthetic_walk(lambda leg, t: 0.0), 0.1) is None
    # R2 a quarter cycle off its group: beyond a tolerance of 0.1, within one of 0.3.
    off = lambda leg, t: 0.25 if leg == "R2" else tripod(leg, t)
    assert tripod_transient(synthetic_walk(off), 0.1) is None
    assert tripod_transient(synthetic_walk(off), 0.3) == pytest.approx(5.0, abs=0.11)


def test_the_header_gives_the_evolutions_time_on_these_cores_and_across_mpi_ranks():
    from types import SimpleNamespace
    from reproduction.report import time_lines
    runs = [SimpleNamespace(result={"seconds": 5400.0, "threads": 2}),
            SimpleNamespace(result={"seconds": 3600.0, "threads": 1})]
    [line, _] = time_lines(runs)
    assert "took 2.5 h of wall time, one run at a time, each on 1 or 2 workers" in line
    assert "so about 2.4 h" in line                 # 0.97 x 9,000 s, measured for 2 ranks on 2 cores
    assert "puts it at about 4 min" in line         # 14,400 core seconds / (64 cores x 0.85), modelled


def test_a_runs_result_keeps_its_thread_count(tmp_path):
    import json
    from reproduction.measures import read_result
    (tmp_path / "result.json").write_text(json.dumps({
        "best": {"selected_fitness": 3.0, "rescored": {"mean": 4.0, "std": 1.0}}, "generations": 97,
        "trials": 48500, "seconds": 700.0, "threads": 2, "stop_reason": "trial budget spent"}))
    assert read_result(tmp_path)["threads"] == 2
    assert read_result(tmp_path)["build"] == "unknown"  # a result.json from before builds were recorded


def test_the_header_names_the_builds_that_evolved_the_runs_when_they_are_not_this_commit():
    from types import SimpleNamespace
    from reproduction.report import build_lines
    runs = [SimpleNamespace(result={"build": b}) for b in ("14c195c-dirty", "14c195c-dirty", "cbcfb05")]
    [line, _] = build_lines(runs, "5a4ecf5")
    assert "evolved by evodyn 14c195c-dirty (2 runs), cbcfb05 (1 run)" in line
    assert build_lines([SimpleNamespace(result={"build": "5a4ecf5"})], "5a4ecf5") == []


class MixedWalkerStudy:
    """Mixed walkers whose walks with and without sensors are given as (distance, step frequency,
    phase spread); every gait seed walks the same."""

    def __init__(self, walks):
        self.walks = walks

    def runs(self, experiment):
        return list(self.walks)

    def gait(self, run, seed, lesion=False):
        distance, frequency, spread = self.walks[run][lesion]
        return {"distance": distance, "step_frequency": frequency, "tripod": None, "in_phase_deviation": None,
                "tripod_tolerance": 0.1, "legs": {"L1": {"swing_onsets": 10, "phase_spread": spread}}}

    def walk_trace(self, run, lesion=False):
        return {"time": [0.0, 220.0]}

    def figure(self, name):
        return name


def test_the_mixed_walker_claim_holds_when_half_the_walkers_meet_all_three_statements(monkeypatch):
    from reproduction import claims_locomotion
    monkeypatch.setattr(claims_locomotion.figures, "save", lambda *args, **kwargs: None)
    monkeypatch.setattr(claims_locomotion.figures, "gait_panel", lambda *args, **kwargs: None)
    good = ((300.0, 0.2, 0.05), (200.0, 0.1, 0.10))   # faster, cleaner, two thirds of the distance
    slow_without = ((300.0, 0.2, 0.05), (100.0, 0.1, 0.10))   # a third of the distance without
    shuffles_without = ((300.0, 0.2, 0.05), (50.0, 0.05, 0.20))
    judged = lambda *walks: claims_locomotion.mixed_walker(MixedWalkerStudy({StagesRun("walker_mixed", f"w{k}"): w for k, w in enumerate(walks)}))

    half = judged(good, slow_without)
    assert half.verdict == REPRODUCED and half.why.startswith("1 of 2 (95% interval")
    assert any("earlier rule" in line and PARTLY in line for line in half.numbers)
    assert any(line.startswith("| w1 | yes | yes | no | no |") for line in half.numbers)
    assert judged(good, slow_without, slow_without).verdict == PARTLY   # 1 of 3: fewer than half
    assert judged(shuffles_without).verdict == PARTLY   # faster and cleaner, but hardly walks without
    assert judged(((100.0, 0.1, 0.10), (100.0, 0.2, 0.05))).verdict == NOT   # only walks without


def test_the_time_left_is_the_mean_of_finished_runs_of_the_same_experiment_or_family():
    from reproduction.plan import Experiment, RunSpec
    from reproduction.runs import left_text, time_left
    standard = Experiment("standard", "c.toml", "chemotaxis", {"paper": 3})
    crossover = Experiment("crossover", "c.toml", "chemotaxis", {"paper": 3})
    walker = Experiment("walker", "w.toml", "walker", {"paper": 3})
    finished = [(standard, 600.0), (standard, 1000.0), (crossover, 200.0)]
    pending = [RunSpec(standard, 3), RunSpec(crossover, 2)]
    assert time_left(pending, finished, jobs=1) == 800.0 + 200.0
    assert time_left(pending, finished, jobs=2) == 500.0
    assert time_left([RunSpec(Experiment("random", "c.toml", "chemotaxis", {}), 1)], finished, 1) == 600.0
    assert time_left([RunSpec(walker, 1)], finished, 1) is None   # no walker has finished yet
    assert left_text(None) == "" and left_text(time_left([], finished, 1)) == ""
    assert left_text(1000.0) == "; about 17 min of runs left"
    assert left_text(9000.0) == "; about 2.5 h of runs left"


def test_the_status_counts_each_experiments_runs_and_estimates_the_rest_from_the_finished():
    from types import SimpleNamespace
    from reproduction.runs import status_lines
    standard = SimpleNamespace(name="chemotaxis_standard", family="chemotaxis")
    literal = SimpleNamespace(name="chemotaxis_literal", family="chemotaxis")
    specs = [SimpleNamespace(name=f"{e.name}-seed{k}", experiment=e, seed=k) for e in (standard, literal) for k in (1, 2, 3)]
    states = {"chemotaxis_standard-seed1": "finished", "chemotaxis_standard-seed2": "unfinished",
              "chemotaxis_standard-seed3": "stale", "chemotaxis_literal-seed1": "finished"}

    class Folders:
        def state(self, spec):
            return states.get(spec.name, "absent")

        def seconds(self, spec):
            return {"chemotaxis_standard-seed1": 600.0, "chemotaxis_literal-seed1": 1800.0}[spec.name]

        def progress(self, spec):
            return 12500, 48000

    lines = status_lines(Folders(), specs, jobs=1)
    assert lines[0] == ("chemotaxis_standard: 1 of 3 finished; under way: seed 2 at 12,500 of 48,000 trials; "
                        "1 to start again (another config or body)")
    assert lines[1] == "chemotaxis_literal: 1 of 3 finished; 2 to start"
    # Left: two standard runs at 600 s and two literal runs at 1,800 s, one at a time: 4,800 s.
    assert lines[2].startswith("2 of 6 runs finished; about 1.3 h of runs left, 1 at a time")


def test_a_run_of_the_plan_counts_only_the_runs_still_to_evolve_in_its_time_left():
    from types import SimpleNamespace
    from reproduction.runs import run_all
    walker = SimpleNamespace(name="walker_mixed", family="walker", leg_controller_from=None)
    specs = [SimpleNamespace(name=f"walker_mixed-seed{k}", experiment=walker, seed=k) for k in (1, 2, 3, 4)]
    seconds = {"walker_mixed-seed1": 600.0, "walker_mixed-seed2": 1800.0, "walker_mixed-seed3": 1200.0,
               "walker_mixed-seed4": 1200.0}
    finished = {"walker_mixed-seed1", "walker_mixed-seed2"}

    class Folders:
        def state(self, spec):
            return "finished" if spec.name in finished else "absent"

        def seconds(self, spec):
            return seconds[spec.name]

        def bring_up_to_date(self, spec):
            if spec.name in finished:
                return "reused"
            finished.add(spec.name)
            return "started"

    said = []
    assert run_all(Folders(), specs, 1, said.append) == {}
    # Two runs left after the reused ones, each as long as the mean of the two finished: 2 x 1,200 s.
    assert said[0].startswith("[1/4] walker_mixed-seed1: reused") and said[0].endswith("about 40 min of runs left")
    assert said[1].endswith("about 40 min of runs left")
    assert said[2].startswith("[3/4] walker_mixed-seed3: started") and said[2].endswith("about 20 min of runs left")
    assert "left" not in said[3]


class PopulationStudy:
    """Chemotaxis runs at population 100 and 500, each given as (re-scored best, stop reason)."""

    def __init__(self, small, standard):
        from types import SimpleNamespace
        from reproduction.claims_evaluation import SMALL_POPULATION, STANDARD

        def runs(name, population, outcomes):
            return [SimpleNamespace(name=f"{name}-seed{k + 1}", config={"ga.population_size": population},
                                    result={"rescored": best, "stop_reason": stop, "generations": 10})
                    for k, (best, stop) in enumerate(outcomes)]
        self.arms = {SMALL_POPULATION: runs(SMALL_POPULATION, 100, small), STANDARD: runs(STANDARD, 500, standard)}

    def runs(self, experiment):
        return self.arms[experiment]

    def figure(self, name):
        return name


def test_premature_convergence_counts_runs_stopped_by_convergence_at_a_nonsolution(monkeypatch):
    from reproduction import claims_evaluation
    monkeypatch.setattr(claims_evaluation.figures, "save", lambda *args, **kwargs: None)
    solved, budget = (10.0, "trial budget spent"), (2000.0, "trial budget spent")
    converged = (5000.0, "population converged (bias 0.99)")
    judged = lambda small, standard: claims_evaluation.population_size(PopulationStudy(small, standard))

    both = judged([solved, converged], [solved, solved])
    assert both.verdict == REPRODUCED and "premature in 1 of 2" in both.why
    # A nonsolution at the end of the budget is not premature convergence, but the report counts it.
    budget_only = judged([solved, budget], [solved])
    assert budget_only.verdict == PARTLY
    assert budget_only.why.startswith("some population-100 run solves the task, but population 100 converges "
                                      "prematurely no more often than 500")
    assert any("1 of 2 and 0 of 1" in line for line in budget_only.numbers)
    never_solves = judged([converged], [solved])
    assert never_solves.verdict == PARTLY and never_solves.why.startswith(
        "population 100 converges prematurely more often than 500, but no population-100 run solves the task")
    assert judged([budget], [solved]).verdict == NOT
