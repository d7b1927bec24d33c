#!/usr/bin/env bash
# Chemotaxis acceptance (sections 3 and 4): five seeds of the standard GA with the
# Appendix settings (configs/chemotaxis.toml, 48,000 trials). A seed passes when its best
# genome, scored over 100 fresh neuron-state draws as the paper measures the error (the
# predetermined starts, trials of exactly T: `evodyn score`), has a mean error below 200 px^2,
# and ends within 20 px of the patch centre from at least 90% of 100 random starts that
# evolution never saw. Prints one row per seed and the count of passing seeds; "re-scored" is
# the run's own re-score (the same measure over the run's draws, which chose best.json).
#
# Environment: EVODYN (the CLI, default build/bin/evodyn), OUT (runs folder, default
# runs/chemotaxis_acceptance), SEEDS (default "1 2 3 4 5"), THREADS (default 2).
# A seed whose run folder already holds result.json, made with today's config and body, is
# analysed, not re-run; one made otherwise (say before the config's encoding.grid existed) is moved
# aside to FOLDER.superseded and run again, by the reproduction's rule (experiments/run_is_current.py).
# Folders are named like experiments/reproduce.py's (chemotaxis_standard-seedN): with
# OUT=experiments/runs/paper the reproduction's three standard runs are seeds 1-3 of this
# acceptance, and the reverse.
# On a fresh clone `python3 experiments/reproduce.py --scale paper --only chemotaxis_standard --runs-only`
# restores those three from their committed archives (experiments/results/paper) first.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
evodyn="${EVODYN:-$repo/build/bin/evodyn}"
out="${OUT:-$repo/runs/chemotaxis_acceptance}"
seeds="${SEEDS:-1 2 3 4 5}"
threads="${THREADS:-2}"
mkdir -p "$out"

printf '%-5s %9s %10s %11s %9s %9s %9s %6s %6s\n' seed seconds selected "re-scored" error success remains gens pass
passed=0
total=0
for seed in $seeds; do
  run="$out/chemotaxis_standard-seed$seed"
  options=(--config "$repo/configs/chemotaxis.toml" --seed "$seed")
  if [[ -f "$run/result.json" ]] &&
     ! python3 "$repo/experiments/run_is_current.py" --evodyn "$evodyn" "$run" -- "${options[@]}"; then
    echo "$run: made with another config or body; moved to $run.superseded" >&2
    rm -rf "$run.superseded"
    mv "$run" "$run.superseded"
  fi
  if [[ ! -f "$run/result.json" ]]; then
    "$evodyn" evolve "${options[@]}" --threads "$threads" --out "$run" --quiet
  fi
  "$evodyn" analyze behavior --genome "$run/best.json" --starts 100 --seed 1000 --json > "$run/behavior.json"
  "$evodyn" score --genome "$run/best.json" --draws 100 --seed 1000 --threads "$threads" --json > "$run/score.json"
  seconds=$(jq '.seconds' "$run/result.json")
  selected=$(jq '.best.selected_fitness' "$run/result.json")
  rescored=$(jq '.best.rescored.mean' "$run/result.json")
  error=$(jq '.mean' "$run/score.json")
  generations=$(jq '.generations' "$run/result.json")
  success=$(jq '.success_fraction' "$run/behavior.json")
  remains=$(jq '.remains_fraction' "$run/behavior.json")
  verdict=$(jq -n --argjson e "$error" --argjson s "$success" 'if $e < 200 and $s >= 0.9 then "yes" else "no" end' -r)
  [[ "$verdict" == yes ]] && passed=$((passed + 1))
  total=$((total + 1))
  printf '%-5s %9.0f %10.2f %11.2f %9.2f %9.2f %9.2f %6s %6s\n' "$seed" "$seconds" "$selected" "$rescored" "$error" \
    "$success" "$remains" "$generations" "$verdict"
done
echo "passed $passed of $total seeds (need 4 of 5)"
