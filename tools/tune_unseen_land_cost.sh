#!/usr/bin/env bash
# Chooses the route's cost of charted land no scan has shown (`unseen_land_cost` of
# dstar_lite, `route_unseen_land_cost` of the guided generalist) on the TRAINING charts, or
# with TUNE_ON=validation on the six validation coasts (tools/tuning_suites.sh), so
# the held-out suite stays unseen by the choice:
#
#   tools/tune_unseen_land_cost.sh [BUILD_DIR] [OUT_DIR] [EPISODES] [COSTS] [PRIOR_CELLS]
#
# COSTS (default "0 4 8 16 32 64 128"; 0 = the chart's land is a wall) is tried for both
# planners on the 16 charts of config/scenarios/generalist_train_wide.yaml, EPISODES
# (default 50) random pairs per chart with the zero-shot suite's rules (2-8 km apart, step
# limit 400, 500 m radar) and its known and partial knowledge blocks, suite seed 5 (the
# zero-shot tables use 1 and 2). PRIOR_CELLS (default none; the README's "8" and
# "2 4 8 16 32 64") adds, per N, both planners at c = 32 learning the cost from the scans
# (`unseen_land_prior_cells: N`, `route_unseen_land_prior_cells: N`); LANDMASS_CELLS="0 2 ..."
# in the environment runs each of those per landmass too, one variant per M
# (`unseen_land_landmass_prior_cells: M`; 0: chart-wide classes only). Prints success, mean
# path / optimum, SPL and timeouts per planner and mode, pooled over the charts
# (tools/pooled_table.py), and writes OUT_DIR/tune.md.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(realpath "${1:-$root/build}")"
out="$(realpath -m "${2:-$root/runs/tune_unseen_land_cost}")"
episodes="${3:-50}"
costs="${4:-0 4 8 16 32 64 128}"
prior_cells="${5:-}"
usv="$build/bin/usv"
[ -x "$usv" ] || { echo "tune_unseen_land_cost: $usv not found: build first (tools/build.sh)" >&2; exit 1; }
mkdir -p "$out/planners"

. "$root/tools/tuning_suites.sh"
head="$(tuning_suite_head "$root" "$out" "$episodes" "known partial")"
{
  echo "$head"
  echo "planners:"
  for w in $costs; do
    printf 'plugin: dstar_lite\nunseen_land_cost: %s\n' "$w" > "$out/planners/dstar_lite_$w.yaml"
    printf 'plugin: policy\nmodel: %s\ndeterministic: true\nshield: true\nroute_unseen_land_cost: %s\n' \
      "$root/models/generalist_guided.safetensors" "$w" > "$out/planners/guided_$w.yaml"
    echo "  dstar_lite_$w: $out/planners/dstar_lite_$w.yaml"
    echo "  guided_$w: $out/planners/guided_$w.yaml"
  done
  for n in $prior_cells; do
    for m in ${LANDMASS_CELLS:-0}; do
      # LANDMASS_CELLS unset: the names and configs of the tables before it.
      local_tag="${LANDMASS_CELLS:+_landmass_$m}"
      landmass=""
      [ "$m" = 0 ] || landmass="unseen_land_landmass_prior_cells: $m"
      { printf 'plugin: dstar_lite\nunseen_land_cost: 32\nunseen_land_prior_cells: %s\n' "$n"
        [ -z "$landmass" ] || echo "$landmass"; } > "$out/planners/dstar_lite_32_learned_$n$local_tag.yaml"
      { printf 'plugin: policy\nmodel: %s\ndeterministic: true\nshield: true\nroute_unseen_land_cost: 32\nroute_unseen_land_prior_cells: %s\n' \
          "$root/models/generalist_guided.safetensors" "$n"
        [ -z "$landmass" ] || echo "route_$landmass"; } > "$out/planners/guided_32_learned_$n$local_tag.yaml"
      echo "  dstar_lite_32_learned_$n$local_tag: $out/planners/dstar_lite_32_learned_$n$local_tag.yaml"
      echo "  guided_32_learned_$n$local_tag: $out/planners/guided_32_learned_$n$local_tag.yaml"
    done
  done
} > "$out/suite.yaml"
"$usv" suite --config "$out/suite.yaml" --out "$out/suite" > /dev/null

"$root/tools/pooled_table.py" "$out/suite/results.json" | tee "$out/tune.md"
