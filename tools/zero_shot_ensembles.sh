#!/usr/bin/env bash
# The generalists as ensembles of their 3 training seeds (config/planners/generalist_ensemble.yaml,
# generalist_guided_ensemble.yaml) beside the shipped single models and D* Lite, on the four
# held-out pair sets of tools/generalist_seeds.sh (docs/generalisation.md, "Ensembles"; ~4 min on an idle machine):
#
#   tools/zero_shot_ensembles.sh [BUILD_DIR] [OUT_DIR]
#
# Each suite is the shipped one without A* and the guided variants, plus the two ensembles:
# config/suites/zero_shot.yaml (pair seed 1 and, as "new pairs", 2), zero_shot_utm.yaml and
# zero_shot_fresh.yaml. Tables: OUT_DIR/{seed1,seed2,utm,fresh}/results.md.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(realpath "${1:-$root/build}")"
out="$(realpath -m "${2:-$root/runs/zero_shot_ensembles}")"
usv="$build/bin/usv"
[ -x "$usv" ] || { echo "zero_shot_ensembles: $usv not found: build first (tools/build.sh)" >&2; exit 1; }
mkdir -p "$out"
run() {  # NAME SUITE PAIR_SEED
  local name="$1" suite="$root/config/suites/$2.yaml" seed="$3"
  sed -e "s|^  - \.\./|  - $root/config/|" -e "s|: \.\./planners/|: $root/config/planners/|" \
      -e '/^  generalist_guided_trust_chart: /d' -e '/^  generalist_guided_fixed_price: /d' \
      -e '/^  astar: /d' -e "s|^seed: .*|seed: $seed|" \
      -e "s|^  generalist_guided: \(.*\)|  generalist_guided: \1\n  generalist_ensemble: $root/config/planners/generalist_ensemble.yaml\n  generalist_guided_ensemble: $root/config/planners/generalist_guided_ensemble.yaml|" \
      "$suite" > "$out/$name.yaml"
  grep -q '^  generalist_guided_ensemble: ' "$out/$name.yaml" \
    || { echo "zero_shot_ensembles: $suite has no generalist_guided planner" >&2; exit 1; }
  "$usv" suite --config "$out/$name.yaml" --out "$out/$name" > /dev/null
  echo "zero_shot_ensembles: $out/$name/results.md"
}
run seed1 zero_shot 1
run seed2 zero_shot 2
run utm zero_shot_utm 1
run fresh zero_shot_fresh 1
