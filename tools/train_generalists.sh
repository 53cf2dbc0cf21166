#!/usr/bin/env bash
# Regenerates both shipped generalists in one command, the way they were made:
#
#   tools/train_generalists.sh [BUILD_DIR] [OUT_DIR] [--install]
#
#   1. config/train/generalist_guided.yaml       from scratch, 4e6 steps (~18 min on an idle core, Dec 22)
#   2. config/train/generalist_guided_long.yaml  from 1, 3e6 steps       (~14 min): the guided one
#   3. config/train/generalist.yaml              from 1, 1e6 steps       (~5 min)
#   4. config/train/generalist_long.yaml         from 3, 1e7 steps       (~45 min): the pure one
# into OUT_DIR/{guided_4e6,guided,pure_1e6,pure} (default runs/generalists). A stage whose model exists
# is not trained again, and each writes checkpoints, so an interrupted run continues where
# it stopped when run again. --install copies 2 and 4 (model, summary, curve) into models/.
# The same seed, thread count and instruction set give the same bytes (README,
# "Learners: usv train"). USV_TRAIN_STEPS=N gives every stage N steps instead (a smoke run).
# USV_TRAIN_SEED=S trains every stage with seed S instead of the configs' 1 (the README's
# 3-seed tables: seeds 2 and 3 into their own OUT_DIR, without --install).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(realpath "${1:-$root/build}")"
out="$(realpath -m "${2:-$root/runs/generalists}")"
install="${3:-}"
usv="$build/bin/usv"
[ -x "$usv" ] || { echo "train_generalists: $usv not found: build first (tools/build.sh)" >&2; exit 1; }
mkdir -p "$out"

. "$root/tools/train_stage.sh"
stage() {  # NAME CONFIG [INIT_FROM]
  train_stage "$usv" train_generalists "$out/$1" "$root/$2" "${3:-}" \
    ${USV_TRAIN_SEED:+--seed "$USV_TRAIN_SEED"} ${USV_TRAIN_STEPS:+--steps "$USV_TRAIN_STEPS"}
}
stage guided_4e6 config/train/generalist_guided.yaml
stage guided config/train/generalist_guided_long.yaml "$out/guided_4e6/model.safetensors"
stage pure_1e6 config/train/generalist.yaml "$out/guided_4e6/model.safetensors"
stage pure config/train/generalist_long.yaml "$out/pure_1e6/model.safetensors"

if [ "$install" = --install ]; then
  for pair in "guided generalist_guided" "pure generalist"; do
    set -- $pair
    cp "$out/$1/model.safetensors" "$root/models/$2.safetensors"
    cp "$out/$1/summary.json" "$root/models/$2.summary.json"
    cp "$out/$1/curve.png" "$root/models/$2.curve.png"
  done
  echo "train_generalists: installed models/generalist_guided.* and models/generalist.*"
fi
