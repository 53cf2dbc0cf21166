# shellcheck shell=bash
# Sourced by the tools that run models over 3 seeds on every held-out pair set
# (generalist_seeds.sh, unknown_cost_seeds.sh), so the sets are listed once:
#
#   on_held_out_pair_sets ROOT BUILD_DIR OUT_DIR TRAIN_CONFIG KEYS
#
# runs tools/zero_shot_seeds.sh (models already in OUT_DIR/seedS/model.safetensors) on the
# suite's pairs (seed 1), new pairs on the same charts (SUITE_SEED=2), the UTM grids
# (config/suites/zero_shot_utm.yaml), the fresh coasts (zero_shot_fresh.yaml), the outside
# check's coasts (zero_shot_outside.yaml) and the fresh coasts II (zero_shot_fresh2.yaml, Dec 25
# 2026). SEEDS_TAG and EXTRA_PLANNERS pass through.
on_held_out_pair_sets() {
  local root="$1" build="$2" dir="$3" config="$4" keys="$5" suite
  "$root/tools/zero_shot_seeds.sh" "$build" "$dir" "" "$config" "$keys"
  SUITE_SEED=2 "$root/tools/zero_shot_seeds.sh" "$build" "$dir" "" "$config" "$keys"
  for suite in utm fresh outside fresh2; do
    "$root/tools/zero_shot_seeds.sh" "$build" "$dir" "" "$config" "$keys" \
      "$root/config/suites/zero_shot_$suite.yaml"
  done
}
