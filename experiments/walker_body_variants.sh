#!/usr/bin/env bash
# Which term of the body makes evolution settle on a pronk rather than the tripod? Evolves
# hexapods on variants of the shipped insect that each take one group of a leg's dynamics from
# Beer's LeggedAgent code, and tallies the gaits of the evolved walkers: WALKS walks of WALK time
# units from fresh starts each (`evodyn analyze gait --walks`). A seed counts as a statically
# stable tripod when at least half of its walks are tripods without a fall (the acceptance rule).
#
# Variants (`evodyn body` options on mjcf/insect.xml):
#   shipped  the body as shipped: stance force 1/3 per unit command, swing acceleration 0.5 with a
#            terminal speed of 1 rad per time unit, velocity decay 0.1
#   beer     Beer's leg code: stance force 0.05, swing acceleration 0.5 x 0.05 = 0.025, undamped
#            swing, no velocity decay (his MaxLegForce scales the swing torque too)
#   swing    only the swing as Beer's (acceleration 0.025, undamped); stance and decay as shipped
#   decay    the shipped body with the velocity decay of the body before issue 17 (0.5 for 0.1)
#   spacing  the shipped leg with the hips 16 apart fore and aft instead of 12.5, so that one
#            tripod's triangle holds the centre of mass over the leg's whole range (a foot reaches
#            15 sin 30 = 7.5 fore and aft; the triangle L1 R2 L3 holds it while the feet are less
#            than half the spacing from their hips)
#   wide     the hips 22 apart (added after the co-evolution of docs/COEVOLUTION.md, left free up to
#            24, drove the spacing to 22-23 in every run): one tripod's triangle holds the centre
#            of mass with 3.5 to spare at either end of the stroke, so a sloppy switch still stands
#   thrust   the shipped body with a stance force of 2 per unit command for 1/3 (added after wide
#            seeds 1-2 pronked): a tripod pushing at full command reaches the maximum velocity
#            within one time unit, so six feet down are hardly faster than three, and a fall at a
#            switch costs a tripod a fraction of a step rather than the speed it built
#   sensor   the shipped body, the controller's angle sensor read as Beer's code reads it: 5 at the
#            limit pi/6 (task.angle_input_scale = 9.5493) rather than in radians
#   nodpe    the shipped body evolved without Dynamic Parameter Encoding (ga.dpe = false): no zoom
#            can fix the sign of a coupling weight before the legs' coordination is selected
#   slide    the shipped body whose planted feet slide while it has fallen (task.fallen_stance =
#            slide; added after uncoupled legs were seen to fall into phase): each leg turns under
#            its own command through a fall instead of waiting, so a fall no longer resets phases
#   slide16  slide on the spacing-16 body (added after slide's Appendix-budget tripods fell at every
#            switch, where a lone tripod's triangle at the back of its stroke loses the centre of
#            mass): the two causes found, each removed
#
#   SEEDS="1 2 3 4" VARIANTS="beer shipped swing spacing wide thrust decay sensor nodpe" CONFIG=configs/walker_quick.toml \
#     OUT=experiments/runs/body_variants bash experiments/walker_body_variants.sh
# Resumable: finished runs are kept, unfinished ones resume from their checkpoints.
set -euo pipefail

EVODYN=${EVODYN:-build/bin/evodyn}
OUT=${OUT:-runs/body_variants}
CONFIG=${CONFIG:-configs/walker_quick.toml}
SEEDS=${SEEDS:-"1 2 3 4"}
VARIANTS=${VARIANTS:-"beer shipped swing spacing wide thrust decay sensor nodpe"}
THREADS=${THREADS:-2}
WALK=${WALK:-220}
WALKS=${WALKS:-20}
mkdir -p "$OUT"

body_options() {
  case "$1" in
    shipped | sensor | nodpe | slide) ;;
    beer) echo "--stance-force 0.05 --swing-acceleration 0.025 --swing-speed 0 --velocity-decay 0" ;;
    swing) echo "--swing-acceleration 0.025 --swing-speed 0" ;;
    spacing | slide16) echo "--hip-spacing 16" ;;
    wide) echo "--hip-spacing 22" ;;
    thrust) echo "--stance-force 2" ;;
    decay) echo "--velocity-decay 0.5" ;;
    *) echo "unknown variant $1" >&2; exit 1 ;;
  esac
}

config_options() {
  case "$1" in
    sensor) echo "--set task.angle_input_scale=9.5493" ;;
    nodpe) echo "--set ga.dpe=false" ;;
    slide | slide16) echo "--set task.fallen_stance=slide" ;;
  esac
}

for variant in $VARIANTS; do
  body="$OUT/$variant.xml"
  # shellcheck disable=SC2046  # the options are words
  [[ -f "$body" ]] || "$EVODYN" body --out "$body" $(body_options "$variant") > /dev/null
  for seed in $SEEDS; do
    dir="$OUT/$variant-seed$seed"
    if [[ ! -f "$dir/result.json" ]]; then
      if [[ -f "$dir/checkpoint.json" ]]; then
        "$EVODYN" evolve --resume "$dir" --threads "$THREADS" --quiet
      else
        # shellcheck disable=SC2046
        "$EVODYN" evolve --config "$CONFIG" --model "$body" $(config_options "$variant") --seed "$seed" \
          --threads "$THREADS" --quiet --out "$dir"
      fi
    fi
    [[ -f "$dir/gait.json" ]] ||
      "$EVODYN" analyze gait --genome "$dir/best.json" --duration "$WALK" --walks "$WALKS" --json > "$dir/gait.json"
  done
done

OUT="$OUT" SEEDS="$SEEDS" VARIANTS="$VARIANTS" python3 - <<'PY' | tee "$OUT/table.md"
import json, os
out = os.environ["OUT"]
seeds = os.environ["SEEDS"].split()
print("| body | seed | stable tripods | tripods | all legs in phase | without a fall | speed (min-max) | seed a stable tripod |")
print("|---|---|---|---|---|---|---|---|")
found = {}
for variant in os.environ["VARIANTS"].split():
    found[variant] = 0
    for seed in seeds:
        with open(f"{out}/{variant}-seed{seed}/gait.json") as f:
            w = json.load(f)["walks"]
        stable = w["stable_tripod"] * 2 >= w["count"]
        found[variant] += stable
        s = w["speed"]
        print(f"| {variant} | {seed} | {w['stable_tripod']} | {w['tripod']} | {w['in_phase']} | {w['without_falls']} | "
              f"{s['mean']:.2f} ({s['min']:.2f}-{s['max']:.2f}) | {'yes' if stable else 'no'} |")
    print(f"| {variant} | all | | | | | | {found[variant]} of {len(seeds)} |")
# The rule, fixed before the runs (docs/ACCEPTANCE.md): a variant removes the cause when at least
# 3 of 4 seeds are stable tripods while the shipped body has at most 1.
if "shipped" in found and len(seeds) == 4:
    print()
    for variant, n in found.items():
        if variant != "shipped":
            verdict = "removes the cause" if n >= 3 and found["shipped"] <= 1 else "does not remove the cause"
            print(f"- {variant}: {n} of 4 against shipped {found['shipped']} of 4: {verdict}")
PY
