#!/usr/bin/env bash
# Chooses the route's cost of a cell neither the chart nor a scan has shown (`unknown_cost`
# of dstar_lite, `route_unknown_cost` of the pure generalist) on the TRAINING charts, or with
# TUNE_ON=validation on the six validation coasts (tools/tuning_suites.sh), so the
# held-out suites stay unseen by the choice:
#
#   tools/tune_unknown_cost.sh [BUILD_DIR] [OUT_DIR] [EPISODES] [COSTS]
#
# COSTS (default "1 1.5 2 3 4"; 1 = unknown is free, the paper's assumption) is tried for
# D* Lite and for the pure generalist (models/generalist.safetensors with its shipped
# settings) on the 16 charts of config/scenarios/generalist_train_wide.yaml, EPISODES
# (default 200) random pairs per chart with the zero-shot suite's rules (2-8 km apart, step
# limit 400, 500 m radar), unknown mode, suite seed 5 (the zero-shot tables use 1 and 2).
# Prints success, mean path / optimum, SPL and timeouts per planner, pooled over the charts
# (tools/pooled_table.py), and writes OUT_DIR/tune.md. ~40 s for 200 pairs on an idle core.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(realpath "${1:-$root/build}")"
out="$(realpath -m "${2:-$root/runs/tune_unknown_cost}")"
episodes="${3:-200}"
costs="${4:-1 1.5 2 3 4}"
usv="$build/bin/usv"
[ -x "$usv" ] || { echo "tune_unknown_cost: $usv not found: build first (tools/build.sh)" >&2; exit 1; }
mkdir -p "$out/planners"

. "$root/tools/tuning_suites.sh"
head="$(tuning_suite_head "$root" "$out" "$episodes" "unknown")"
# The shipped pure generalist's config, its model's path made absolute, its route's price swept.
pure_config() {
  grep -v -e '^#' -e '^route_unknown_cost:' "$root/config/planners/generalist.yaml" |
    sed "s|^model: .*|model: $root/models/generalist.safetensors|"
}
{
  echo "$head"
  echo "planners:"
  for u in $costs; do
    printf 'plugin: dstar_lite\nunknown_cost: %s\n' "$u" > "$out/planners/dstar_lite_$u.yaml"
    { pure_config; echo "route_unknown_cost: $u"; } > "$out/planners/pure_$u.yaml"
    echo "  dstar_lite_$u: $out/planners/dstar_lite_$u.yaml"
    echo "  pure_$u: $out/planners/pure_$u.yaml"
  done
} > "$out/suite.yaml"
"$usv" suite --config "$out/suite.yaml" --out "$out/suite" > /dev/null

"$root/tools/pooled_table.py" "$out/suite/results.json" | tee "$out/tune.md"
