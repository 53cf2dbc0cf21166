# shellcheck shell=bash
# Sourced by the tools that train the generalists in stages, each continuing the one before
# (train_generalists.sh, train_architectures.sh, compare_step_sizes.sh):
#
#   train_stage USV TOOL DIR CONFIG [INIT_FROM] [USV_TRAIN_ARG...]
#
# Trains CONFIG into DIR with checkpoints every 5e5 steps, from INIT_FROM's weights (none or
# "": from scratch), passing the rest to `usv train` (--seed S, --steps N). A stage whose
# DIR/model.safetensors exists is done and not trained again; one with only a checkpoint was
# interrupted and resumes from it, so a long chain continues where it stopped when run again.
train_stage() {
  local usv="$1" tool="$2" dir="$3" config="$4" init="${5:-}"
  shift $(( $# < 5 ? $# : 5 ))
  if [ -f "$dir/model.safetensors" ]; then echo "$tool: $dir is done"; return; fi
  local resume=()
  [ -f "$dir/checkpoint.safetensors" ] && resume=(--resume "$dir")
  "$usv" train --config "$config" ${init:+--init-from "$init"} --checkpoint-every 500000 \
    --out "$dir" "$@" "${resume[@]}"
}
