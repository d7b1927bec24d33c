"""What to run at each scale: experiments (one paper condition each), their run counts and budgets."""
from dataclasses import dataclass, field


@dataclass(frozen=True)
class Budget:
    """Overrides of a config's GA settings; None keeps the config's (the Appendix) value."""
    population_size: int | None = None
    total_trials: int | None = None
    mutation_rate: float | None = None
    rescore_draws: int | None = None

    def assignments(self):
        keys = {"ga.population_size": self.population_size, "ga.total_trials": self.total_trials,
                "ga.mutation_rate": self.mutation_rate, "run.rescore_draws": self.rescore_draws}
        return [f"{k}={v}" for k, v in keys.items() if v is not None]


@dataclass(frozen=True)
class Experiment:
    name: str            # also the prefix of its run folders
    config: str          # repo path of the config
    family: str          # chemotaxis, leg or walker: picks the budget
    runs: dict           # scale -> number of runs (seeds 1..n)
    # Name of the experiment whose run k's best.json becomes task.leg_controller of run k.
    leg_controller_from: str | None = None
    # KEY=VALUE settings on top of the config and the scale's budget: the condition a claim varies.
    sets: tuple = ()


@dataclass(frozen=True)
class RunSpec:
    experiment: Experiment
    seed: int
    assignments: tuple = field(default_factory=tuple)

    @property
    def name(self):
        return f"{self.experiment.name}-seed{self.seed}"


EXPERIMENTS = [
    # Section 4, Figs. 4-8 (the paper: 3 standard, 3 crossover-only, one of each other mode).
    Experiment("chemotaxis_standard", "configs/chemotaxis.toml", "chemotaxis", {"quick": 3, "paper": 3}),
    Experiment("chemotaxis_random", "configs/chemotaxis_random.toml", "chemotaxis", {"quick": 1, "paper": 1}),
    Experiment("chemotaxis_selection", "configs/chemotaxis_selection.toml", "chemotaxis", {"quick": 1, "paper": 1}),
    Experiment("chemotaxis_crossover", "configs/chemotaxis_crossover.toml", "chemotaxis", {"quick": 3, "paper": 3}),
    Experiment("chemotaxis_mutation_0.0002", "configs/chemotaxis_mutation_0.0002.toml", "chemotaxis", {"quick": 1, "paper": 1}),
    Experiment("chemotaxis_mutation_0.008", "configs/chemotaxis_mutation_0.008.toml", "chemotaxis", {"quick": 1, "paper": 1}),
    Experiment("chemotaxis_mutation_0.08", "configs/chemotaxis_mutation_0.08.toml", "chemotaxis", {"quick": 1, "paper": 1}),
    # Section 3.2: "a few experiments" with one chemical sensor, five- and six-neuron architectures;
    # ten runs of each at paper scale, so that the single-sensor claim rests on 20 agents.
    Experiment("chemotaxis_single_sensor_5", "configs/chemotaxis_single_sensor_5.toml", "chemotaxis", {"quick": 1, "paper": 10}),
    Experiment("chemotaxis_single_sensor_6", "configs/chemotaxis_single_sensor_6.toml", "chemotaxis", {"quick": 1, "paper": 10}),
    # Section 5.2: five leg controllers per sensor condition.
    Experiment("leg_reflexive", "configs/leg_reflexive.toml", "leg", {"quick": 2, "paper": 5}),
    Experiment("leg_cpg", "configs/leg_cpg.toml", "leg", {"quick": 2, "paper": 5}),
    Experiment("leg_mixed", "configs/leg_mixed.toml", "leg", {"quick": 2, "paper": 5}),
    # Section 5.3: 4 hexapods with sensors, 5 without, 2 mixed; the modular count is not given.
    # The mixed walker's behavioural claim (Fig. 13) is judged on 20 of them, not the paper's 2.
    Experiment("walker_reflexive", "configs/walker_reflexive.toml", "walker", {"quick": 1, "paper": 4}),
    Experiment("walker_cpg", "configs/walker_cpg.toml", "walker", {"quick": 1, "paper": 5}),
    Experiment("walker_mixed", "configs/walker_mixed.toml", "walker", {"quick": 1, "paper": 20}),
    Experiment("walker_modular", "configs/walker_modular.toml", "walker", {"quick": 1, "paper": 3},
               leg_controller_from="leg_reflexive"),
    # The chemotaxis model as section 3.1 states it (claims_literal.py): the standard GA, ten runs so
    # that its behavioural claims rest on more than a few agents, and random sampling.
    Experiment("chemotaxis_literal", "configs/chemotaxis_literal.toml", "chemotaxis", {"quick": 3, "paper": 10}),
    Experiment("chemotaxis_literal_random", "configs/chemotaxis_literal.toml", "chemotaxis", {"quick": 1, "paper": 1},
               sets=("ga.mode=random",)),
    # Section 3.2's remarks on the evaluation, each a condition of the standard chemotaxis run.
    # Evaluation time: T of 50 and 200 beside the standard 100.
    Experiment("chemotaxis_duration_50", "configs/chemotaxis.toml", "chemotaxis", {"quick": 2, "paper": 3},
               sets=("task.duration=50",)),
    Experiment("chemotaxis_duration_200", "configs/chemotaxis.toml", "chemotaxis", {"quick": 2, "paper": 3},
               sets=("task.duration=200",)),
    # Far against near evaluation points: all eight starts at 0.85 or at 0.3 of the half-diagonal.
    Experiment("chemotaxis_far_starts", "configs/chemotaxis.toml", "chemotaxis", {"quick": 2, "paper": 3},
               sets=("task.start_distance=[0.85]",)),
    Experiment("chemotaxis_near_starts", "configs/chemotaxis.toml", "chemotaxis", {"quick": 2, "paper": 3},
               sets=("task.start_distance=[0.3]",)),
    # Fewer than three evaluation points: 1, 2 and 4 far starts, T fixed as in the paper (a jittered
    # T would itself penalise passing by).
    *(Experiment(f"chemotaxis_starts_{n}", "configs/chemotaxis.toml", "chemotaxis", {"quick": 2, "paper": 3},
                 sets=(f"task.start_count={n}", "task.start_distance=[0.85]", "task.duration_jitter=0"))
      for n in (1, 2, 4)),
    # Premature convergence at population 100 against the standard runs' 500, same trial budget.
    Experiment("chemotaxis_population_100", "configs/chemotaxis.toml", "chemotaxis", {"quick": 3, "paper": 5},
               sets=("ga.population_size=100",)),
]

# Paper scale keeps every config's Appendix settings; quick scale shrinks the budgets so that
# the whole plan fits in about a quarter of an hour on two cores. The locomotion mutation rate
# is raised at quick scale (as configs/walker_quick.toml does): with 60-120 generations of 100,
# the Appendix's 0.0001 (0.02 flips per genome) leaves the search to crossover alone.
BUDGETS = {
    "paper": {"chemotaxis": Budget(), "leg": Budget(), "walker": Budget()},
    "quick": {
        "chemotaxis": Budget(population_size=100, total_trials=8000, rescore_draws=30),
        "leg": Budget(population_size=100, total_trials=6000, mutation_rate=0.002, rescore_draws=20),
        "walker": Budget(population_size=100, total_trials=8000, mutation_rate=0.002, rescore_draws=10),
    },
}

# Smoke scale: one tiny run per experiment, to check the whole pipeline in a few minutes.
BUDGETS["smoke"] = {
    "chemotaxis": Budget(population_size=20, total_trials=200, rescore_draws=3),
    "leg": Budget(population_size=20, total_trials=200, mutation_rate=0.002, rescore_draws=2),
    "walker": Budget(population_size=20, total_trials=200, mutation_rate=0.002, rescore_draws=2),
}

SCALES = tuple(BUDGETS)


def run_count(experiment, scale):
    return 1 if scale == "smoke" else experiment.runs[scale]


def experiment(name):
    for e in EXPERIMENTS:
        if e.name == name:
            return e
    raise KeyError(name)


def run_specs(scale, selected, runs_dir):
    """The runs of the selected experiments (and of the experiments they need), in dependency order."""
    wanted = set(selected)
    for e in EXPERIMENTS:
        if e.name in wanted and e.leg_controller_from:
            wanted.add(e.leg_controller_from)
    specs = []
    for e in EXPERIMENTS:
        if e.name not in wanted:
            continue
        for seed in range(1, run_count(e, scale) + 1):
            assignments = list(BUDGETS[scale][e.family].assignments()) + list(e.sets)
            if e.leg_controller_from:
                source = experiment(e.leg_controller_from)
                source_seed = (seed - 1) % run_count(source, scale) + 1
                assignments.append(f"task.leg_controller={runs_dir}/{source.name}-seed{source_seed}/best.json")
            specs.append(RunSpec(e, seed, tuple(assignments)))
    return specs
