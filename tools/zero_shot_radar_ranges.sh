#!/usr/bin/env bash
# The fresh-coast suite (config/suites/zero_shot_fresh.yaml) at other radar ranges than the
# 500 m the generalists were trained with: each range replaces range_m in copies of the
# suite's scenarios, the classical planners and the shipped generalists run on the same
# pairs, and OUT_DIR/rRANGE/results.md holds each suite's tables (docs/generalisation.md, "Other radar ranges").
#
#   tools/zero_shot_radar_ranges.sh [BUILD_DIR] [OUT_DIR] [RANGES]
#
# RANGES defaults to "1000 1500" (metres); below 354 m on 250 m cells the radar cannot see the
# diagonal neighbours and the tools warn.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(realpath "${1:-$root/build}")"
out="$(realpath -m "${2:-$root/runs/zero_shot_radar_ranges}")"
ranges="${3:-1000 1500}"
usv="$build/bin/usv"
[ -x "$usv" ] || { echo "zero_shot_radar_ranges: $usv not found: build first (tools/build.sh)" >&2; exit 1; }
suite="$root/config/suites/zero_shot_fresh.yaml"
for r in $ranges; do
  dir="$out/r$r"
  mkdir -p "$dir/scenarios"
  for sc in $(sed -n 's|^  - \.\./scenarios/\(.*\)$|\1|p' "$suite"); do
    sed -e "s|\.\./\.\./charts/|$root/config/charts/|" -e "s|^  range_m: .*|  range_m: $r|" \
      "$root/config/scenarios/$sc" > "$dir/scenarios/$(basename "$sc")"
  done
  sed -e "s|^  - \.\./scenarios/heldout_utm/|  - $dir/scenarios/|" -e "s|: \.\./planners/|: $root/config/planners/|" \
    "$suite" > "$dir/suite.yaml"
  "$usv" suite --config "$dir/suite.yaml" --out "$dir" > /dev/null
  echo "zero_shot_radar_ranges: radar $r m: $dir/results.md"
done
