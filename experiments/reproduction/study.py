"""What the claims read: the finished runs of each experiment and analyses of their best genomes."""
import functools
from dataclasses import dataclass
from pathlib import Path

from . import measures, plan
from .runs import EvodynError


@dataclass(eq=False)  # identity: the analysis caches key on runs
class Run:
    name: str
    seed: int
    folder: Path     # absolute
    genome: str      # best.json, as a repo path for evodyn

    @functools.cached_property
    def log(self):
        return measures.read_log(self.folder)

    @functools.cached_property
    def result(self):
        return measures.read_result(self.folder)

    @functools.cached_property
    def config(self):
        return measures.run_config(self.folder)


class Study:
    def __init__(self, evodyn, folders, scale, runs_repo_dir, figures_dir, analysis_dir):
        self.evodyn = evodyn
        self.repo = evodyn.repo
        self.scale = scale
        self.figures_dir = Path(figures_dir)
        self.analysis_dir = Path(analysis_dir)
        self.figures = []  # figure files written, for the report
        specs = plan.run_specs(scale, [e.name for e in plan.EXPERIMENTS], runs_repo_dir)
        self._runs = {}
        for spec in specs:
            if folders.state(spec) == "finished":
                folder = folders.folder(spec).resolve()
                run = Run(spec.name, spec.seed, folder, str(Path(runs_repo_dir) / spec.name / "best.json"))
                self._runs.setdefault(spec.experiment.name, []).append(run)
        self.planned = {e.name: plan.run_count(e, scale) for e in plan.EXPERIMENTS}

    def runs(self, experiment):
        return self._runs.get(experiment, [])

    def missing(self, *experiments):
        """The experiments with fewer finished runs than the scale plans: a claim on them waits for all."""
        return [f"{e} ({len(self.runs(e))} of {self.planned[e]})" for e in experiments
                if len(self.runs(e)) < self.planned[e]]

    def figure(self, name):
        self.figures.append(name)
        return self.figures_dir / name

    def scratch(self, run, what):
        return self.analysis_dir / run.name / what

    # -- cached analyses ------------------------------------------------------------------
    @functools.lru_cache(maxsize=None)
    def behavior(self, run, starts=100):
        return self.evodyn.json("analyze", "behavior", "--genome", run.genome, "--starts", starts, "--seed", 1)

    @functools.lru_cache(maxsize=None)
    def clamp_sweep(self, run):
        return self.evodyn.json("analyze", "clamp", "--genome", run.genome, "--sweep", "--seed", 1)

    @functools.lru_cache(maxsize=None)
    def clamp(self, run, left, right):
        return self.evodyn.json("analyze", "clamp", "--genome", run.genome, "--left", left, "--right", right,
                                "--seed", 1)["clamps"][0]

    @functools.lru_cache(maxsize=None)
    def gait(self, run, seed, lesion=False):
        return measures.gait(self.evodyn, run.genome, seed=seed, lesion=lesion)

    @functools.lru_cache(maxsize=None)
    def walk_traces(self, run, starts):
        return measures.walk_traces(self.evodyn, run.genome, self.scratch(run, "walks"), starts)

    @functools.lru_cache(maxsize=None)
    def stages(self, run, walks=3):
        """`evodyn analyze stages` on the run (every generation's best walked `walks` times), or
        None for a run saved before lineages were kept."""
        try:
            return self.evodyn.json("analyze", "stages", "--run", run.folder, "--walks", walks, "--every", 1)
        except EvodynError as e:
            if "no lineage" in str(e):
                return None
            raise

    @functools.lru_cache(maxsize=None)
    def walk_trace(self, run, lesion=False, start_fraction=None):
        out = self.scratch(run, f"walk{'-lesion' if lesion else ''}")
        return measures.walk_trace(self.evodyn, run.genome, out, start_fraction=start_fraction, lesion=lesion)

    def arena(self, run):
        model = run.config["task.model"]
        numeric = lambda name: measures.model_numeric(self.repo, model, name)
        return numeric("arena_half_width"), numeric("patch_radius")

