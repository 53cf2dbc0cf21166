#!/usr/bin/env bash
# Sweeps one setting of the `policy` planner (config/planners/generalist*.yaml) on the
# TRAINING charts, or with TUNE_ON=validation on the six validation coasts
# (config/charts/validation/README.md: real coasts the models never saw, where settings are
# chosen since Dec 25 2026), so that the held-out suites stay unseen by the choice:
#
#   tools/tune_policy_setting.sh [BUILD_DIR] [OUT_DIR] [EPISODES] KEY "VALUES" [GUIDED_MODEL PURE_MODEL]
#
# Each value of KEY (revisit_limit, route_margin, ...) replaces the shipped configs' own
# for the guided and the pure generalist, beside dstar_lite, on the 16 charts of
# config/scenarios/generalist_train_wide.yaml, EPISODES (default 50) random pairs per chart
# with the zero-shot suite's rules and all three of its knowledge blocks, suite seed 5 (the
# zero-shot tables use 1 and 2; tools/tuning_suites.sh). Prints success, mean
# path / optimum, SPL and timeouts per planner and mode, pooled over the charts
# (tools/pooled_table.py), then every other value against the first pair by pair (the SPL
# difference with its 95 % interval, the pairs only one reached), and writes OUT_DIR/tune.md. GUIDED_MODEL and PURE_MODEL run other models in those configs (the other
# training seeds, models/seeds/). GENERALISTS="generalist_guided" in the environment sweeps
# only that config (for a key the other does not take, e.g. route_defer_repricing). The value
# "off" leaves KEY out (the planner's default). EXTRA_PLANNERS="NAME=CONFIG ..." adds classical
# planners beside dstar_lite.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(realpath "${1:-$root/build}")"
out="$(realpath -m "${2:-$root/runs/tune_policy_setting}")"
episodes="${3:-50}"
key="${4:?tune_policy_setting: give the KEY to sweep (revisit_limit, route_margin, ...)}"
values="${5:?tune_policy_setting: give the VALUES of $key to try}"
declare -A model=([generalist_guided]="${6:-}" [generalist]="${7:-}")
usv="$build/bin/usv"
[ -x "$usv" ] || { echo "tune_policy_setting: $usv not found: build first (tools/build.sh)" >&2; exit 1; }
mkdir -p "$out/planners"

. "$root/tools/tuning_suites.sh"
head="$(tuning_suite_head "$root" "$out" "$episodes")"
{
  echo "$head"
  echo "planners:"
  echo "  dstar_lite: $root/config/planners/dstar_lite.yaml"
  for extra in ${EXTRA_PLANNERS:-}; do echo "  ${extra%%=*}: $(realpath "${extra#*=}")"; done
  for v in $values; do
    for g in ${GENERALISTS:-generalist_guided generalist}; do
      # The shipped config with its model path made absolute and the setting replaced.
      grep -v "^$key:" "$root/config/planners/$g.yaml" \
        | sed "s|^model: \.\./\.\./|model: $root/|" > "$out/planners/${g}_$v.yaml"
      [ -z "${model[$g]}" ] || sed -i "s|^model: .*|model: $(realpath "${model[$g]}")|" "$out/planners/${g}_$v.yaml"
      [ "$v" = off ] || echo "$key: $v" >> "$out/planners/${g}_$v.yaml"
      echo "  ${g}_$v: $out/planners/${g}_$v.yaml"
    done
  done
} > "$out/suite.yaml"
"$usv" suite --config "$out/suite.yaml" --out "$out/suite" > /dev/null

# Then each value against the first, pair by pair, model by model.
first="${values%% *}" against=()
for v in $values; do
  [ "$v" = "$first" ] && continue
  for g in ${GENERALISTS:-generalist_guided generalist}; do against+=("${g}_$v=${g}_$first"); done
done
"$root/tools/pooled_table.py" "$out/suite/results.json" "${against[@]}" | tee "$out/tune.md"
