"""Numbers taken from finished run folders: logs, results, and analyses made with evodyn."""
import csv
import json
import math
import statistics
import xml.etree.ElementTree as ElementTree
from pathlib import Path


def read_log(folder):
    with open(Path(folder) / "log.csv", newline="") as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def read_result(folder):
    result = json.loads((Path(folder) / "result.json").read_text())
    rescored = result["best"]["rescored"] or {}
    return {"selected": result["best"]["selected_fitness"], "rescored": rescored.get("mean"),
            "rescored_std": rescored.get("std"), "generations": result["generations"],
            "trials": result["trials"], "seconds": result["seconds"], "threads": result["threads"],
            "stop_reason": result["stop_reason"],
            "build": result.get("build", {}).get("commit", "unknown")}  # the evodyn that evolved it


def run_config(folder):
    return json.loads((Path(folder) / "best.json").read_text())["config"]


def column(rows, key):
    return [r[key] for r in rows]


def spread(values):
    """(mean, min, max) of the values that exist."""
    values = [v for v in values if v is not None]
    if not values:
        return None
    return statistics.fmean(values), min(values), max(values)


def value_at_trials(rows, key, trials):
    """The key's value in the last generation that ended at or before `trials` evaluations."""
    before = [r for r in rows if r["trials"] <= trials]
    return (before[-1] if before else rows[0])[key]


def log_curve_distance(a, b):
    """Root-mean-square difference of two curves in decades, over the longer one (the shorter,
    a run that stopped early on convergence, keeps its last value)."""
    n = max(len(a), len(b))
    pad = lambda c: c + [c[-1]] * (n - len(c))
    return math.sqrt(statistics.fmean((math.log10(x) - math.log10(y)) ** 2 for x, y in zip(pad(a), pad(b))))


def mean_curve(curves):
    """Geometric mean per generation over runs, each padded with its last value."""
    n = max(len(c) for c in curves)
    padded = [c + [c[-1]] * (n - len(c)) for c in curves]
    return [math.exp(statistics.fmean(math.log(c[g]) for c in padded)) for g in range(n)]


def spearman(xs, ys):
    def ranks(values):
        order = sorted(range(len(values)), key=lambda i: values[i])
        r = [0.0] * len(values)
        for rank, i in enumerate(order):
            r[i] = float(rank)
        return r
    if len(xs) < 3:
        return None
    rx, ry = ranks(xs), ranks(ys)
    try:
        return statistics.correlation(rx, ry)
    except statistics.StatisticsError:
        return None


def model_numeric(repo, model, name):
    """A custom numeric of a shipped MJCF model (task.model names a file under mjcf/)."""
    root = ElementTree.parse(Path(repo) / "mjcf" / Path(model).name).getroot()
    for numeric in root.iter("numeric"):
        if numeric.get("name") == name:
            return float(numeric.get("data").split()[0])
    raise KeyError(f"{model}: no custom numeric {name}")


# ---- chemotaxis --------------------------------------------------------------------------

def read_trajectories(replay_dir):
    """trajectory.csv of `evodyn replay` as {trial: {column: [values]}}."""
    trials = {}
    with open(Path(replay_dir) / "trajectory.csv", newline="") as f:
        for row in csv.DictReader(f):
            t = trials.setdefault(int(row["trial"]), {k: [] for k in ("time", "x", "y", "heading", "distance")})
            for k in t:
                t[k].append(float(row[k]))
    return trials


def chemotaxis_replay(evodyn, genome, out, starts=None, random_starts=None, duration=None, seed=1):
    args = ["replay", "--genome", genome, "--out", out, "--seed", seed]
    if random_starts:
        args += ["--starts", random_starts]
    for s in starts or []:
        args += ["--start", ",".join(f"{v:.6g}" for v in s)]
    if duration:
        args += ["--duration", duration]
    evodyn(*args)
    return read_trajectories(out)


def looping(trace, success_radius, window_steps=50):
    """How a path loops: full turns made before arriving, and the Spearman correlation between
    the loop radius (path length / heading change per window) and the distance to the patch
    (positive: the loops tighten as the agent nears the patch)."""
    heading, x, y, d = trace["heading"], trace["x"], trace["y"], trace["distance"]
    arrive = next((i for i, v in enumerate(d) if v <= success_radius), len(d))
    turning, radii, distances = 0.0, [], []
    for start in range(0, max(0, arrive - window_steps), window_steps):
        length = turn = 0.0
        for i in range(start + 1, start + window_steps + 1):
            step = heading[i] - heading[i - 1]
            step = (step + math.pi) % (2 * math.pi) - math.pi
            turn += step
            length += math.hypot(x[i] - x[i - 1], y[i] - y[i - 1])
        turning += abs(turn)
        if abs(turn) > 1e-3 and length > 1e-3:
            radii.append(length / abs(turn))
            distances.append(statistics.fmean(d[start:start + window_steps]))
    return {"turns": turning / (2 * math.pi), "radius_distance_correlation": spearman(radii, distances),
            "arrived": arrive < len(d)}


# ---- legs and walkers --------------------------------------------------------------------

def gait(evodyn, genome, seed=1, lesion=False, duration=None):
    args = ["analyze", "gait", "--genome", genome, "--seed", seed]
    if lesion:
        args.append("--lesion")
    if duration:
        args += ["--duration", duration]
    return evodyn.json(*args)


def walk_trace(evodyn, genome, out, start_fraction=None, lesion=False, duration=None):
    """trace_0.csv of `evodyn replay` for a leg or walker genome, as {column: [values]}."""
    args = ["replay", "--genome", genome, "--out", out]
    if start_fraction is not None:
        args += ["--start", f"{start_fraction}"]
    if lesion:
        args.append("--lesion")
    if duration:
        args += ["--duration", duration]
    evodyn(*args)
    with open(Path(out) / "trace_0.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def walk_traces(evodyn, genome, out, starts, seed=1):
    """trace_<k>.csv of `evodyn replay --starts N` for a walker genome: one {column: [values]} per walk."""
    evodyn("replay", "--genome", genome, "--out", out, "--starts", starts, "--seed", seed)
    traces = []
    for k in range(starts):
        with open(Path(out) / f"trace_{k}.csv", newline="") as f:
            rows = list(csv.DictReader(f))
        traces.append({c: [float(r[c]) for r in rows] for c in rows[0]})
    return traces


TRIPOD_GROUPS = ({"L1", "R2", "L3"}, {"R1", "L2", "R3"})


def tripod_transient(trace, tolerance):
    """Time from the walk's start to the first step cycle (L1's swing onset to the next) from which
    every cycle is a tripod: each leg's swing onset within `tolerance` of a cycle from its group's
    phase (L1, R2, L3 at 0; R1, L2, R3 at 0.5). None when the walk never settles into one."""
    time = trace["time"]
    onsets = {}
    for column, down in trace.items():
        if column.startswith("foot_down_"):
            onsets[column[len("foot_down_"):]] = [time[k] for k in range(1, len(down)) if down[k - 1] >= 0.5 > down[k]]
    if set(onsets) != set().union(*TRIPOD_GROUPS) or len(onsets["L1"]) < 3:
        return None
    cycles = list(zip(onsets["L1"], onsets["L1"][1:]))

    def is_tripod(begin, end):
        for leg, times in onsets.items():
            target = 0.0 if leg in TRIPOD_GROUPS[0] else 0.5
            inside = [(t - begin) / (end - begin) for t in times if begin <= t < end]
            if len(inside) != 1 or abs((inside[0] - target + 0.5) % 1.0 - 0.5) > tolerance:
                return False
        return True

    settled = None
    for begin, end in reversed(cycles):
        if not is_tripod(begin, end):
            break
        settled = begin
    return None if settled is None else settled - time[0]


def mean_phase_spread(gait_json):
    spreads = [leg["phase_spread"] for leg in gait_json["legs"].values() if leg["phase_spread"] is not None]
    return statistics.fmean(spreads) if spreads else None
