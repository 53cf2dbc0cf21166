#!/usr/bin/env bash
# Step sizes or steps (docs/generalisation.md, "Step sizes or steps?"): what the pure generalist's
# 1e7-step stage adds over its 1e6-step one, taken apart on the TRAINING charts so the held-out
# suites stay unseen:
#
#   tools/compare_step_sizes.sh [BUILD_DIR] [OUT_DIR] [EPISODES] [SEED...]
#
# The 1e7-step stage (config/train/generalist_long.yaml) differs from the 1e6-step model it starts
# from in three ways: 9e6 more steps, 16 real charts instead of 4, step sizes decaying to 0. For each
# SEED (default 1 2 3) three 1e6-step runs are trained into OUT_DIR/seedS (default runs/stepsize),
# two of them continuing that model: flat_1e6, config/train/generalist_wide.yaml (16 charts, constant step
# sizes), and decay_1e6, generalist_long.yaml with --steps 1000000 (16 charts, step sizes decaying to
# 0 over those steps); and again_1e6, the shipped 1e7-step model continued by generalist_long.yaml with
# --steps 1000000 (a second decay: does more of it bring the network closer to its route?). The models
# flat and decay continue are runs/generalists_seedS/{guided_4e6,pure_1e6},
# tools/train_generalists.sh's stages 1 and 3 with USV_TRAIN_SEED=S (trained here if missing, ~20 min
# each on an idle core). Then tools/tune_policy_setting.sh (the shipped configs, revisit_limit 2,
# EPISODES, default 100, pairs per training chart) runs five pure models of the seed: the 1e6-step
# start, flat, decay, the shipped 1e7-step one (models/generalist.safetensors for seed 1,
# models/seeds/generalist_seedS.safetensors otherwise) and again, into OUT_DIR/seedS/tune/{start,flat,
# decay,long,again}/tune.md, and prints their unknown-mode rows. A stage whose model exists is not trained
# again. Times (Dec 24, 3-4 runs side by side): flat and decay ~5 min each, a tune ~1 min.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(realpath "${1:-$root/build}")"
out="$(realpath -m "${2:-$root/runs/stepsize}")"
episodes="${3:-100}"
shift $(( $# < 3 ? $# : 3 ))
seeds=("$@")
[ ${#seeds[@]} -gt 0 ] || seeds=(1 2 3)
usv="$build/bin/usv"
[ -x "$usv" ] || { echo "compare_step_sizes: $usv not found: build first (tools/build.sh)" >&2; exit 1; }

. "$root/tools/train_stage.sh"
stage() {  # DIR SEED CONFIG [INIT_FROM] [--steps N]
  local dir="$1" seed="$2" config="$3" init="${4:-}"
  shift $(( $# < 4 ? $# : 4 ))
  train_stage "$usv" compare_step_sizes "$dir" "$root/$config" "$init" --seed "$seed" "$@"
}
tune() {  # DIR GUIDED_MODEL PURE_MODEL
  [ -f "$1/tune.md" ] && { echo "compare_step_sizes: $1/tune.md is done"; return; }
  "$root/tools/tune_policy_setting.sh" "$build" "$1" "$episodes" revisit_limit 2 "$2" "$3" > /dev/null
}

for s in "${seeds[@]}"; do
  gen="$root/runs/generalists_seed$s"
  long="$root/models/seeds/generalist_seed$s.safetensors"
  [ "$s" = 1 ] && long="$root/models/generalist.safetensors"
  [ -f "$long" ] || { echo "compare_step_sizes: seed $s has no shipped 1e7-step model ($long)" >&2; exit 1; }
  stage "$gen/guided_4e6" "$s" config/train/generalist_guided.yaml
  stage "$gen/pure_1e6" "$s" config/train/generalist.yaml "$gen/guided_4e6/model.safetensors"
  stage "$out/seed$s/flat_1e6" "$s" config/train/generalist_wide.yaml "$gen/pure_1e6/model.safetensors"
  stage "$out/seed$s/decay_1e6" "$s" config/train/generalist_long.yaml "$gen/pure_1e6/model.safetensors" \
    --steps 1000000
  stage "$out/seed$s/again_1e6" "$s" config/train/generalist_long.yaml "$long" --steps 1000000
  guided="$gen/guided_4e6/model.safetensors"
  tune "$out/seed$s/tune/start" "$guided" "$gen/pure_1e6/model.safetensors"
  tune "$out/seed$s/tune/flat" "$guided" "$out/seed$s/flat_1e6/model.safetensors"
  tune "$out/seed$s/tune/decay" "$guided" "$out/seed$s/decay_1e6/model.safetensors"
  tune "$out/seed$s/tune/long" "$guided" "$long"
  tune "$out/seed$s/tune/again" "$guided" "$out/seed$s/again_1e6/model.safetensors"
done

# The pure model's row (generalist_2: the pure config with revisit_limit 2), unknown mode.
{
  echo "| seed | 1e6-step start | + 1e6 flat | + 1e6 decaying | + 1e7 decaying (shipped) | shipped + 1e6 decaying |"
  echo "|---|---|---|---|---|---|"
  for s in "${seeds[@]}"; do
    row="| $s"
    for t in start flat decay long again; do
      cell="$(awk -F'|' '$2 ~ /^ generalist_2 / {gsub(/^ +| +$/, "", $5); print $5}' "$out/seed$s/tune/$t/tune.md")"
      row="$row | $cell"
    done
    echo "$row |"
  done
} | tee "$out/step_sizes.md"
