#!/usr/bin/env bash
# Section 5 acceptance experiments: single legs evolved reflexive, as central pattern
# generators and mixed; the lesion of their sensors; hexapods evolved from scratch with sensors
# (reflexive) and without (CPG), how many reach a statically stable tripod; mixed hexapods walked
# with and without sensors. Prints one table, with how many walks pronk (every leg in phase,
# falling in every swing) beside the stable tripods.
#
# Each controller is walked WALKS times (default 20) from fresh random leg angles and neuron
# states (`evodyn analyze gait --walks`): one walk's verdict can be luck. A hexapod seed
# reaches a statically stable tripod when at least half of its walks are tripods without a
# fall (the table also says which of them reach 70% of the best mean speed seen, the rule of
# the rounds before the body matched the paper).
#
# Defaults are the paper's budgets (80,000 trials per leg run, 100,000 per hexapod run,
# population 500); smaller budgets for a look:
#   SEEDS="1 2" LEG_TRIALS=10000 WALKER_TRIALS=20000 POP=100 experiments/walker_acceptance.sh
# Finished runs (result.json present) made with the same config and body are reused, so the script
# can be re-run to add seeds; an unfinished one (killed, or stopped at a session's end) resumes from
# its checkpoint; one made otherwise (another budget, another body, or a config from
# before encoding.grid existed) is moved aside to FOLDER.superseded and run again, by the
# reproduction's rule (experiments/run_is_current.py).
# Run folders are named like experiments/reproduce.py's (NAME-seedN): with OUT=experiments/runs/paper
# and the paper's budgets, the reproduction reuses these runs and these reuse its runs.
# The reproduction's finished runs are committed as archives (experiments/results/paper); on a fresh
# clone `python3 experiments/reproduce.py --scale paper --only 'leg_*' 'walker_*' --runs-only` restores
# them into experiments/runs/paper first, and this script then reuses them instead of evolving them.
set -euo pipefail

EVODYN=${EVODYN:-build/bin/evodyn}
OUT=${OUT:-runs/walker_acceptance}
LEG_OUT=${LEG_OUT:-$OUT}     # single-leg runs, when their budget differs from the hexapods'
MIXED_OUT=${MIXED_OUT:-$OUT} # mixed hexapod runs, likewise
SEEDS=${SEEDS-"1 2 3 4 5"}      # hexapod seeds; an empty list runs none
LEG_SEEDS=${LEG_SEEDS-$SEEDS}   # single-leg seeds (fresh hexapod seeds can reuse legs 1-5)
CPG_SEEDS=${CPG_SEEDS-"1 2 3 4 5"}
MIXED_SEEDS=${MIXED_SEEDS-"1 2"}
LEG_TRIALS=${LEG_TRIALS:-80000}
WALKER_TRIALS=${WALKER_TRIALS:-100000}
POP=${POP:-500}
MUTATION=${MUTATION:-}          # empty: the config's (0.0001)
THREADS=${THREADS:-2}
WALK=${WALK:-220}               # time units walked when judging a controller
WALKS=${WALKS:-20}              # walks from fresh starts per controller
PARTS=${PARTS:-"legs walkers"}  # run only some of the experiments; the table needs both
mkdir -p "$OUT" "$LEG_OUT" "$MIXED_OUT"

evolve() {  # folder of runs, config name, seed, trials
  local dir="$1/$2-seed$3"
  shift
  local options=(--config "configs/$1.toml" --seed "$2" --set "ga.total_trials=$3" --set "ga.population_size=$POP")
  [[ -n "$MUTATION" ]] && options+=(--set "ga.mutation_rate=$MUTATION")
  if [[ -f "$dir/result.json" ]]; then
    python3 experiments/run_is_current.py --evodyn "$EVODYN" "$dir" -- "${options[@]}" && return 0
    echo "$dir: made with another config or body; moved to $dir.superseded" >&2
    rm -rf "$dir.superseded"
    mv "$dir" "$dir.superseded"
  fi
  if [[ -f "$dir/checkpoint.json" ]]; then
    echo "resuming $1 seed $2 ($3 trials)" >&2
    "$EVODYN" evolve --resume "$dir" --threads "$THREADS" --quiet >&2
    return
  fi
  echo "evolving $1 seed $2 ($3 trials)" >&2
  "$EVODYN" evolve "${options[@]}" --threads "$THREADS" --quiet --out "$dir" >&2
}

judge() {  # folder of runs, run name, seed: gait of the best genome with and without sensors, as JSON files
  local dir="$1/$2-seed$3"
  "$EVODYN" analyze gait --genome "$dir/best.json" --duration "$WALK" --walks "$WALKS" --json > "$dir/gait_sensors.json"
  "$EVODYN" analyze gait --genome "$dir/best.json" --duration "$WALK" --walks "$WALKS" --lesion --json > "$dir/gait_lesion.json"
}

if [[ " $PARTS " == *" legs "* ]]; then
  for condition in reflexive cpg mixed; do
    for seed in $LEG_SEEDS; do
      evolve "$LEG_OUT" "leg_$condition" "$seed" "$LEG_TRIALS"
      judge "$LEG_OUT" "leg_$condition" "$seed"
    done
  done
fi
if [[ " $PARTS " == *" walkers "* ]]; then
  for seed in $SEEDS; do
    evolve "$OUT" walker_reflexive "$seed" "$WALKER_TRIALS"
    judge "$OUT" walker_reflexive "$seed"
  done
  for seed in $CPG_SEEDS; do
    evolve "$OUT" walker_cpg "$seed" "$WALKER_TRIALS"
    judge "$OUT" walker_cpg "$seed"
  done
  for seed in $MIXED_SEEDS; do
    evolve "$MIXED_OUT" walker_mixed "$seed" "$WALKER_TRIALS"
    judge "$MIXED_OUT" walker_mixed "$seed"
  done
fi
[[ "$PARTS" == "legs walkers" ]] || exit 0

OUT="$OUT" LEG_OUT="$LEG_OUT" MIXED_OUT="$MIXED_OUT" SEEDS="$SEEDS" LEG_SEEDS="$LEG_SEEDS" CPG_SEEDS="$CPG_SEEDS" \
  MIXED_SEEDS="$MIXED_SEEDS" \
  python3 - <<'PY'
import json, os
out, leg_out, mixed_out = os.environ["OUT"], os.environ["LEG_OUT"], os.environ["MIXED_OUT"]
seeds, leg_seeds = os.environ["SEEDS"].split(), os.environ["LEG_SEEDS"].split()
mixed_seeds, cpg_seeds = os.environ["MIXED_SEEDS"].split(), os.environ["CPG_SEEDS"].split()

def load(run, seed, which):
    folder = leg_out if run.startswith("leg_") else mixed_out if run == "walker_mixed" else out
    with open(f"{folder}/{run}-seed{seed}/gait_{which}.json") as f:
        return json.load(f)

def steps(g):  # swing onsets after the transient
    return min(l["swing_onsets"] for l in g["legs"].values())

def rhythmic(g):  # keeps stepping after the transient: at least three swings per leg
    return steps(g) >= 3

def walks(g):  # the tally over all walks; a file from a single walk counts as one
    return g.get("walks") or {"count": 1, "stable_tripod": int(bool(g.get("tripod")) and g.get("falls", 1) == 0),
                              "speed": {"mean": g["speed"]}}

print(f"{'run':<24}{'seed':>5}{'distance':>10}{'speed':>8}{'steps':>6}{'stable%':>8}"
      f"{'tripod':>7}{'lesion dist':>12}{'lesion steps':>13}{'mean speed':>11}{'stable tripods':>15}{'in phase':>10}")
def row(run, seed, a, b):  # the first walk, then the tally over all walks
    stable = a.get("stable_fraction")
    tripod = a.get("tripod")
    w = walks(a)
    print(f"{run:<24}{seed:>5}{a['distance']:>10.1f}{a['speed']:>8.3f}{steps(a):>6}"
          f"{(100 * stable if stable is not None else float('nan')):>8.1f}"
          f"{('-' if tripod is None else 'yes' if tripod else 'no'):>7}{b['distance']:>12.1f}{steps(b):>13}"
          f"{w['speed']['mean']:>11.3f}{'-' if tripod is None else str(w['stable_tripod']) + ' of ' + str(w['count']):>15}"
          f"{'-' if tripod is None or 'in_phase' not in w else str(w['in_phase']) + ' of ' + str(w['count']):>10}")

summary = []
for condition in ["reflexive", "cpg", "mixed"]:
    run = f"leg_{condition}"
    ok = 0
    for s in leg_seeds:
        a, b = load(run, s, "sensors"), load(run, s, "lesion")
        row(run, s, a, b)
        ok += {"reflexive": rhythmic(a), "cpg": rhythmic(b), "mixed": rhythmic(a) and rhythmic(b)}[condition]
    where = {"reflexive": "with the sensor", "cpg": "without the sensor", "mixed": "both with and without the sensor"}
    summary.append(f"single leg {condition}: {ok} of {len(leg_seeds)} seeds step rhythmically ({where[condition]})")
reflex = [(s, load("leg_reflexive", s, "sensors"), load("leg_reflexive", s, "lesion")) for s in leg_seeds]
stops = sum(rhythmic(a) and not rhythmic(b) for _, a, b in reflex)
summary.append(f"lesion of reflexive legs: {stops} of {len(leg_seeds)} step with the sensor and stop without it")
cpgs = [load("leg_cpg", s, "lesion") for s in leg_seeds]
summary.append(f"CPG legs without sensor: {sum(map(rhythmic, cpgs))} of {len(leg_seeds)} keep stepping")

def stable_tripod(g):  # at least half of the walks are tripods without a fall
    return 2 * walks(g)["stable_tripod"] >= walks(g)["count"]

def hexapods(run, seeds):  # judged as evolved: "sensors" walks use the config's sensor condition
    runs = [(s, load(run, s, "sensors"), load(run, s, "lesion")) for s in seeds]
    for s, a, b in runs: row(run, s, a, b)
    gaits = [(s, a) for s, a, _ in runs]
    if not gaits: return
    best = max(walks(g)["speed"]["mean"] for _, g in gaits)
    good = [s for s, g in gaits if stable_tripod(g)]
    fast = [s for s in good if walks(dict(gaits)[s])["speed"]["mean"] >= 0.7 * best]
    summary.append(f"{run}: {len(good)} of {len(seeds)} seeds reach a statically stable tripod in at least half "
                   f"their walks; seeds {' '.join(good) or '-'} ({len(fast)} of them at >= 70% of the best mean "
                   f"speed seen, {best:.3f})")
    pronks = [s for s, g in gaits if s not in good and 2 * walks(g).get("in_phase", 0) >= walks(g)["count"]]
    summary.append(f"{run} without a stable tripod that pronk (every leg in phase in at least half their walks): "
                   f"{len(pronks)} of {len(seeds) - len(good)}; seeds {' '.join(pronks) or '-'}")

hexapods("walker_reflexive", seeds)
hexapods("walker_cpg", cpg_seeds)  # evolved and walked without sensors (task.sensors = off)
mixed = [(s, load("walker_mixed", s, "sensors"), load("walker_mixed", s, "lesion")) for s in mixed_seeds]
for s, a, b in mixed: row("walker_mixed", s, a, b)
both = sum(rhythmic(a) and rhythmic(b) and a["speed"] > 0 and b["speed"] > 0 for _, a, b in mixed)
faster = sum(walks(a)["speed"]["mean"] > walks(b)["speed"]["mean"] for _, a, b in mixed)
summary.append(f"mixed hexapods: {both} of {len(mixed_seeds)} walk both with and without sensors; "
               f"{faster} of {len(mixed_seeds)} faster with them (mean speed over the walks)")
print()
print("\n".join(summary))
PY
