#!/usr/bin/env bash
# The main job: set up and build, evolve a hexapod walker from scratch on a small budget
# (a few minutes on two cores), then film it and draw its gait. Everything lands in
# runs/quickstart/ (override with the first argument).
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-runs/quickstart}"
bash scripts/build.sh
evodyn=build/bin/evodyn

if [ -f "$out/result.json" ]; then
  echo "== $out already holds a finished run; filming it again"
elif [ -f "$out/checkpoint.json" ]; then
  "$evodyn" evolve --resume "$out"
else
  "$evodyn" evolve --config configs/walker_quick.toml --out "$out"
fi
"$evodyn" analyze gait --genome "$out/best.json" --diagram "$out/gait.png"
"$evodyn" replay --genome "$out/best.json" --out "$out/replay"
"$evodyn" render --genome "$out/best.json" --out "$out/render" --speed 4
cat <<TXT

Done. Look at:
  $out/render/filmstrip.png     the walker, frame by frame
  $out/render/video.mp4         the walk as a video (if ffmpeg is installed)
  $out/gait.png                 gait diagram: one row per leg, black bars = swing
  $out/fitness.png              population mean and best error per generation
  $out/replay/                  per-step CSV, velocity and neuron traces
TXT
