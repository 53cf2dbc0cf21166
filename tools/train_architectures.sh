#!/usr/bin/env bash
# The architecture measurement (docs/generalisation.md, "Architectures"): trains the generalists'
# first two stages with another network or memory crop and runs them on the TRAINING charts beside
# the shipped architecture's same stages, so the held-out suites stay unseen by the choice.
#
#   tools/train_architectures.sh [BUILD_DIR] [OUT_DIR] [EPISODES] [VARIANT...]
#
# VARIANTs (default: wide deep crop) name config/train/architecture/generalist_guided_V.yaml
# (stage 1 of tools/train_generalists.sh, 4e6 steps from scratch) and generalist_V.yaml (stage 3,
# the pure model's 1e6 steps from it), trained into OUT_DIR/V/{guided_4e6,pure_1e6} (default
# runs/architecture; a stage whose model exists is not trained again, and an interrupted one
# resumes from its checkpoint). Each variant's pair is then run by tools/tune_policy_setting.sh
# with the shipped configs (revisit_limit 2), EPISODES (default 100) pairs per training chart, into
# OUT_DIR/V/tune/tune.md. The baseline is the same for the shipped architecture's stages,
# ARCH_BASELINE_DIR (default runs/generalists_seed1, tools/train_generalists.sh's OUT_DIR), into
# OUT_DIR/base/tune/tune.md. USV_TRAIN_SEED=S trains with seed S instead of the configs' 1.
# Times on one core (Dec 22): wide 45 min + 12, deep 25 + 7, crop 35 + 10.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(realpath "${1:-$root/build}")"
out="$(realpath -m "${2:-$root/runs/architecture}")"
episodes="${3:-100}"
shift $(( $# < 3 ? $# : 3 ))
variants=("$@")
[ ${#variants[@]} -gt 0 ] || variants=(wide deep crop)
usv="$build/bin/usv"
[ -x "$usv" ] || { echo "train_architectures: $usv not found: build first (tools/build.sh)" >&2; exit 1; }

. "$root/tools/train_stage.sh"
stage() {  # DIR CONFIG [INIT_FROM]
  train_stage "$usv" train_architectures "$1" "$2" "${3:-}" ${USV_TRAIN_SEED:+--seed "$USV_TRAIN_SEED"}
}
tune() {  # NAME GUIDED_MODEL PURE_MODEL
  [ -f "$out/$1/tune/tune.md" ] && { echo "train_architectures: $out/$1/tune/tune.md is done"; return; }
  "$root/tools/tune_policy_setting.sh" "$build" "$out/$1/tune" "$episodes" revisit_limit 2 "$2" "$3" > /dev/null
}

for v in "${variants[@]}"; do
  guided="$root/config/train/architecture/generalist_guided_$v.yaml"
  [ -f "$guided" ] || { echo "train_architectures: no variant '$v': $guided does not exist" >&2; exit 1; }
  stage "$out/$v/guided_4e6" "$guided"
  # generalist_V.yaml's init_from is runs/architecture/V/guided_4e6; --init-from follows OUT_DIR.
  stage "$out/$v/pure_1e6" "$root/config/train/architecture/generalist_$v.yaml" \
    "$out/$v/guided_4e6/model.safetensors"
  tune "$v" "$out/$v/guided_4e6/model.safetensors" "$out/$v/pure_1e6/model.safetensors"
done
base="$(realpath -m "${ARCH_BASELINE_DIR:-$root/runs/generalists_seed1}")"
if [ -f "$base/guided_4e6/model.safetensors" ] && [ -f "$base/pure_1e6/model.safetensors" ]; then
  tune base "$base/guided_4e6/model.safetensors" "$base/pure_1e6/model.safetensors"
else
  echo "train_architectures: no baseline in $base (tools/train_generalists.sh makes it)" >&2
fi
for d in base "${variants[@]}"; do
  [ -f "$out/$d/tune/tune.md" ] && { echo "## $d"; cat "$out/$d/tune/tune.md"; }
done
