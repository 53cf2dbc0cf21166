#!/usr/bin/env bash
# The shipped generalists over 3 training seeds on the held-out zero-shot suite, the
# README's 3-seed tables in one command (~10 min on an idle machine, Dec 24: five pair sets, five guided configs and the pure one):
#
#   tools/generalist_seeds.sh [BUILD_DIR] [OUT_DIR]
#
# Seed 1 is the shipped model (models/generalist_guided.safetensors, models/generalist.safetensors);
# seeds 2 and 3 are models/seeds/*_seed{2,3}.safetensors, made by the same four stages with
# another seed:
#
#   USV_TRAIN_SEED=2 tools/train_generalists.sh build runs/generalists_seed2   # ~1.5 h on an idle core
#
# Each model goes to OUT_DIR/{guided,pure}/seedS/model.safetensors, and tools/zero_shot_seeds.sh
# (which trains nothing when the models are there) runs it on five sets of pairs: the suite's
# (seed 1), new pairs on the same charts (SUITE_SEED=2), the UTM grids
# (config/suites/zero_shot_utm.yaml), the fresh coasts (zero_shot_fresh.yaml) and the outside
# check's coasts (zero_shot_outside.yaml, Dec 24), and the fresh coasts II (zero_shot_fresh2.yaml,
# Dec 25); the guided
# model with the price of unseen charted land fixed (route_unseen_land_cost: 32, the
# generalist_guided_fixed_price.yaml config), with the route learning the chart's trust
# (route_unseen_land_prior_cells: 8) repriced before each move and after it
# as shipped (generalist_guided.yaml since Dec 24: route_defer_repricing: true), that also per
# landmass (route_unseen_land_landmass_prior_cells: 2, measured and not shipped), and trusting
# the chart.
# Every variant runs with the shipped configs' revisit_limit (LIMIT below; REVISIT_LIMIT=0 in
# the environment runs them without, as the tables before Dec 22 did) and route_tie_tolerance
# (ROUTE_TIE_TOLERANCE=off: without, as before Dec 25) and route_tie_break (ROUTE_TIE_BREAK=off:
# the action order, as before Dec 25 2026), and D* Lite with the goal-bearing
# tie-break runs beside plain D* Lite (EXTRA_PLANNERS).
# Tables: OUT_DIR/{guided,pure}/seeds*.md (the shipped config's: seeds_route_defer_repricing*.md).
# The README's "Where it stands" (the issue's targets) is OUT_DIR/targets.md, tools/targets_table.py.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(realpath "${1:-$root/build}")"
out="$(realpath -m "${2:-$root/runs/generalist_seeds}")"
[ -x "$build/bin/usv" ] || { echo "generalist_seeds: $build/bin/usv not found: build first (tools/build.sh)" >&2; exit 1; }

place() {  # KIND SHIPPED_NAME: seed 1 from models/, seeds 2 and 3 from models/seeds/
  local kind="$1" name="$2"
  for seed in 1 2 3; do
    local model="$root/models/$name.safetensors"
    [ "$seed" = 1 ] || model="$root/models/seeds/${name}_seed$seed.safetensors"
    [ -f "$model" ] || { echo "generalist_seeds: $model not found" >&2; exit 1; }
    mkdir -p "$out/$kind/seed$seed"
    cp "$model" "$out/$kind/seed$seed/model.safetensors"
  done
}

. "$root/tools/held_out_pair_sets.sh"

# The shipped generalist configs' revisit limit (config/planners/generalist*.yaml).
limit="${REVISIT_LIMIT:-$(sed -n 's/^revisit_limit: *\([0-9]*\).*/\1/p' "$root/config/planners/generalist_guided.yaml")}"
[ -n "$limit" ] || { echo "generalist_seeds: no revisit_limit in config/planners/generalist_guided.yaml" >&2; exit 1; }

# And their tie tolerance (absent: the network among all moves, as the tables before Dec 25;
# ROUTE_TIE_TOLERANCE=off in the environment runs them so).
ties="${ROUTE_TIE_TOLERANCE:-$(sed -n 's/^route_tie_tolerance: *\([0-9.]*\).*/\1/p' "$root/config/planners/generalist_guided.yaml")}"
[ "$ties" != off ] || ties=""
# And the route's tie-break (absent: the action order, as the tables before Dec 25 2026;
# ROUTE_TIE_BREAK=off runs them so).
tie_break="${ROUTE_TIE_BREAK:-$(sed -n 's/^route_tie_break: *\([a-z_]*\).*/\1/p' "$root/config/planners/generalist_guided.yaml")}"
[ "$tie_break" != off ] || tie_break=""
# D* Lite with the goal-bearing tie-break beside plain D* Lite: the stronger classical yardstick.
export EXTRA_PLANNERS="${EXTRA_PLANNERS-dstar_lite_bearing=$root/config/planners/dstar_lite_bearing.yaml}"

suites() {  # KIND TRAIN_CONFIG [PLANNER_KEYS]; tables named by the last key, as before the limit
  local dir="$out/$1" config="$root/$2" keys="${3:-}" tag
  tag="${keys##*$'\n'}"; tag="${tag%%:*}"
  keys="revisit_limit: $limit${ties:+$'\n'route_tie_tolerance: $ties}${tie_break:+$'\n'route_tie_break: $tie_break}${keys:+$'\n'$keys}"
  export SEEDS_TAG="$tag"
  on_held_out_pair_sets "$root" "$build" "$dir" "$config" "$keys"
}

place guided generalist_guided
place pure generalist
suites guided config/train/generalist_guided_long.yaml "route_unseen_land_cost: 32"
suites guided config/train/generalist_guided_long.yaml $'route_unseen_land_cost: 32\nroute_unseen_land_prior_cells: 8'
suites guided config/train/generalist_guided_long.yaml $'route_unseen_land_cost: 32\nroute_unseen_land_prior_cells: 8\nroute_defer_repricing: true'
suites guided config/train/generalist_guided_long.yaml $'route_unseen_land_cost: 32\nroute_unseen_land_prior_cells: 8\nroute_defer_repricing: true\nroute_unseen_land_landmass_prior_cells: 2'
suites guided config/train/generalist_guided_long.yaml
suites pure config/train/generalist_long.yaml
python3 "$root/tools/targets_table.py" "$out" > "$out/targets.md"
echo "generalist_seeds: tables in $out/guided/seeds*.md and $out/pure/seeds*.md, the targets in $out/targets.md"
