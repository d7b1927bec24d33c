"""Calling evodyn, and bringing each planned run folder up to date: reuse, resume or start."""
import concurrent.futures
import json
import os
import shutil
import subprocess
import sys
import threading
import time
from pathlib import Path

from . import archive


class EvodynError(RuntimeError):
    pass


class Evodyn:
    """The evodyn CLI, run from the repository root so that repo paths in configs resolve.
    `launcher` (e.g. ["mpirun", "-n", "8", "--hostfile", "hosts"]) starts the commands that
    evaluate across MPI ranks (evolve, score): each run is one MPI job."""

    DISTRIBUTED = ("evolve", "score")

    def __init__(self, binary, repo, launcher=()):
        self.binary = str(Path(binary).resolve())
        self.repo = Path(repo)
        self.launcher = list(launcher)
        self._running = set()  # the evodyn processes now running, for stop()
        self._lock = threading.Lock()
        if not os.access(self.binary, os.X_OK):
            raise EvodynError(f"--evodyn {binary}: not an executable (build it with cmake --build)")

    def __call__(self, *args, log=None):
        launcher = self.launcher if args and args[0] in self.DISTRIBUTED else []
        command = [*launcher, self.binary, *map(str, args)]
        # Its own session: a stop signal for the whole group (Ctrl-C, a batch system's kill) reaches
        # evodyn once, through stop(), not twice, which evodyn takes as "stop now".
        with subprocess.Popen(command, cwd=self.repo, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              text=True, start_new_session=True) as process:
            with self._lock:
                self._running.add(process)
            try:
                stdout, stderr = process.communicate()
            finally:
                with self._lock:
                    self._running.discard(process)
        if log is not None:
            Path(log).write_text(stdout + stderr)
        if process.returncode != 0:
            last = (stderr.strip() or stdout.strip()).splitlines()
            raise EvodynError(f"evodyn {' '.join(map(str, args[:2]))} failed: {last[-1] if last else process.returncode}")
        return stdout

    def stop(self, signal_number):
        """Passes a stop request on to every evodyn running: an evolution saves its checkpoint and
        exits, so that a later invocation resumes it and no run is left going on its own."""
        with self._lock:
            running = list(self._running)
        for process in running:
            process.send_signal(signal_number)

    def json(self, *args):
        return json.loads(self(*args, "--json"))


# Sections of `evodyn info --json` that describe the build, not the experiment.
NOT_CONFIG = {"evaluation"}


def flat_config(info):
    """`evodyn info --json` regrouped into the flat dotted keys a checkpoint stores."""
    flat = {"task.name": info["task"]}
    for section, keys in info.items():
        if isinstance(keys, dict) and section not in NOT_CONFIG:
            prefix = "task" if section == "task_settings" else section
            flat.update({f"{prefix}.{k}": v for k, v in keys.items()})
    return flat


def comparable(config):
    # run.threads never changes a result.
    return {k: v for k, v in config.items() if k != "run.threads"}


def made_as(evodyn, checkpoint, options):
    """Whether the run that saved `checkpoint` is the one `evodyn evolve` with `options` would
    make today: the same config (a run saved before a key existed names no such key, so it
    counts as another config) and the same files read (an edited body or leg controller makes
    it another experiment; checkpoints from before fingerprints cannot tell, and are trusted)."""
    info = evodyn.json("info", *options)
    if comparable(checkpoint.get("config", {})) != comparable(flat_config(info)):
        return False
    return not checkpoint.get("fingerprint") or checkpoint["fingerprint"] == info.get("fingerprint", "")


class RunFolders:
    """The run folders of a plan, and their archives (reproduction/archive.py) in `archive_dir`: a
    finished run is archived, and an archived run whose folder is missing is restored from it."""

    def __init__(self, evodyn, runs_dir, threads, archive_dir=None):
        self.evodyn = evodyn
        self.runs_dir = Path(runs_dir)
        self.threads = threads
        self.archive_dir = Path(archive_dir) if archive_dir else None

    def folder(self, spec):
        return self.runs_dir / spec.name

    def archive(self, spec):
        return self.archive_dir / f"{spec.name}.json.xz" if self.archive_dir else None

    def restore_archived(self, spec):
        archived = self.archive(spec)
        if self.folder(spec).exists() or not archived or not archived.exists():
            return
        try:
            archive.restore(archived, self.folder(spec))
        except archive.ArchiveError as e:  # evolved again, and archived anew
            print(f"reproduce: {e}; the run starts again", file=sys.stderr, flush=True)

    def keep_archived(self, spec):
        """Archives a finished run unless its archive already holds this very result."""
        archived = self.archive(spec)
        checkpoint = json.loads((self.folder(spec) / "checkpoint.json").read_text())
        if not archived or not checkpoint.get("finished"):
            return
        result = (self.folder(spec) / "result.json").read_text()
        try:
            if archived.exists() and archive.unpack(archived)["result.json"] == result:
                return
        except archive.ArchiveError:
            pass
        archive.save(self.folder(spec), archived)

    def options(self, spec):
        sets = [a for assignment in spec.assignments for a in ("--set", assignment)]
        return ["--config", spec.experiment.config, "--seed", spec.seed, *sets]

    def state(self, spec):
        """finished, unfinished or absent, for a folder whose config matches; stale otherwise."""
        self.restore_archived(spec)
        checkpoint = self.folder(spec) / "checkpoint.json"
        if not checkpoint.exists():
            return "absent"
        try:
            saved = json.loads(checkpoint.read_text())
        except (OSError, json.JSONDecodeError):
            return "stale"
        if not made_as(self.evodyn, saved, self.options(spec)):
            return "stale"
        finished = saved.get("finished") and (self.folder(spec) / "result.json").exists()
        return "finished" if finished else "unfinished"

    def bring_up_to_date(self, spec):
        """Returns what was done: reused, resumed or started."""
        folder = self.folder(spec)
        log = self.runs_dir / f"{spec.name}.log"
        state = self.state(spec)
        if state == "finished":
            self.keep_archived(spec)
            return "reused"
        if state == "unfinished":
            self.evodyn("evolve", "--resume", folder, "--threads", self.threads, "--quiet", log=log)
            self.keep_archived(spec)
            return "resumed"
        if state == "stale":
            # A run of another config is kept beside, never silently overwritten.
            aside = folder.with_name(folder.name + ".superseded")
            shutil.rmtree(aside, ignore_errors=True)
            folder.rename(aside)
        self.runs_dir.mkdir(parents=True, exist_ok=True)
        self.evodyn("evolve", *self.options(spec), "--out", folder, "--threads", self.threads, "--quiet", log=log)
        self.keep_archived(spec)
        return "started"

    def seconds(self, spec):
        """The evolution's own time (result.json) of a finished run."""
        return json.loads((self.folder(spec) / "result.json").read_text())["seconds"]

    def progress(self, spec):
        """(trials spent, trial budget) of an unfinished run, from its checkpoint."""
        saved = json.loads((self.folder(spec) / "checkpoint.json").read_text())
        return saved["ga"]["trials"], saved["config"]["ga.total_trials"]


def time_left(pending, finished, jobs):
    """Seconds the pending runs should take, `jobs` at a time: each as long as the mean of the finished
    runs ((experiment, seconds) pairs) of its experiment, or of its family (chemotaxis, leg, walker)
    before one has finished; None while some family has no finished run."""
    def mean(values):
        return sum(values) / len(values) if values else None

    total = 0.0
    for spec in pending:
        same = [t for e, t in finished if e == spec.experiment]
        kin = [t for e, t in finished if e.family == spec.experiment.family]
        estimate = mean(same) if same else mean(kin)
        if estimate is None:
            return None
        total += estimate
    return total / jobs


def amount_text(seconds):
    return f"{seconds / 3600:.1f} h" if seconds >= 3600 else f"{seconds / 60:.0f} min"


def left_text(seconds):
    if not seconds:  # unknown, or nothing left
        return ""
    return f"; about {amount_text(seconds)} of runs left"


def status_lines(folders, specs, jobs):
    """Where a plan stands, without running anything: per experiment its finished runs, the runs
    under way (trials spent of the budget), those to start and those whose config changed (they
    start again), then how long the rest should take."""
    lines, finished_seconds, pending = [], [], []
    for name in dict.fromkeys(spec.experiment.name for spec in specs):
        states = {"finished": 0, "absent": 0, "stale": 0}
        under_way = []
        for spec in (s for s in specs if s.experiment.name == name):
            state = folders.state(spec)
            if state == "finished":
                finished_seconds.append((spec.experiment, folders.seconds(spec)))
            else:
                pending.append(spec)
            if state == "unfinished":
                spent, budget = folders.progress(spec)
                under_way.append(f"seed {spec.seed} at {spent:,} of {budget:,} trials")
            else:
                states[state] += 1
        count = sum(states.values()) + len(under_way)
        parts = [f"{states['finished']} of {count} finished"]
        parts += [f"under way: {', '.join(under_way)}"] if under_way else []
        parts += [f"{states['absent']} to start"] if states["absent"] else []
        parts += [f"{states['stale']} to start again (another config or body)"] if states["stale"] else []
        lines.append(f"{name}: {'; '.join(parts)}")
    done = len(specs) - len(pending)
    left = time_left(pending, finished_seconds, jobs)
    estimate = (f"about {amount_text(left)} of runs left" if left else
                "no estimate yet (a family of experiments has no finished run)" if pending else "nothing")
    lines.append(f"{done} of {len(specs)} runs finished; {estimate}, {jobs} at a time "
                 "(each run as long as the finished runs of its experiment took)")
    return lines


def run_all(folders, specs, jobs, say):
    """Runs the specs, `jobs` at a time; a run that needs another run's result waits for it."""
    needs = {s.name: {d.name for d in specs if s.experiment.leg_controller_from == d.experiment.name} for s in specs}
    done, failed, pending = set(), {}, list(specs)
    # Runs finished before this invocation cost nothing now, but their times say what the rest will take.
    to_run = {s.name for s in specs if folders.state(s) != "finished"}
    finished_seconds = [(s.experiment, folders.seconds(s)) for s in specs if s.name not in to_run]
    total, counter = len(specs), 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        running = {}
        while pending or running:
            for spec in list(pending):
                if len(running) >= jobs:
                    break
                blockers = needs[spec.name] - done
                if blockers & set(failed):
                    failed[spec.name] = "needs a failed run"
                    pending.remove(spec)
                elif not blockers:
                    pending.remove(spec)
                    running[pool.submit(timed, folders.bring_up_to_date, spec)] = spec
            if not running:
                break
            finished, _ = concurrent.futures.wait(running, return_when=concurrent.futures.FIRST_COMPLETED)
            for future in finished:
                spec = running.pop(future)
                counter += 1
                try:
                    what, seconds = future.result()
                    done.add(spec.name)
                    if spec.name in to_run:
                        finished_seconds.append((spec.experiment, folders.seconds(spec)))
                        to_run.discard(spec.name)
                    left = left_text(time_left([s for s in pending + list(running.values()) if s.name in to_run],
                                               finished_seconds, jobs))
                    say(f"[{counter}/{total}] {spec.name}: {what} ({seconds:.0f} s){left}")
                except EvodynError as e:
                    failed[spec.name] = str(e)
                    say(f"[{counter}/{total}] {spec.name}: FAILED: {e}")
    return failed


def timed(function, *args):
    start = time.monotonic()
    result = function(*args)
    return result, time.monotonic() - start
