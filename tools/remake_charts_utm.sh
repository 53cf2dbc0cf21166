#!/usr/bin/env bash
# Remakes every shipped chart that is on a degree grid (crs EPSG:4326) on the UTM grid of
# its centre, with square cells of its nominal resolution, from the same GSHHG shoreline:
#
#   tools/remake_charts_utm.sh [BUILD_DIR] [OUT_DIR]     (default build, config/charts/utm)
#
# OUT_DIR/NAME.yaml (+ .png) for config/charts/NAME.yaml and OUT_DIR/heldout/NAME.yaml for
# the held-out ones, then `usv chart info` of the old and the new beside each other. Why
# the experiments still use the degree charts: config/charts/README.md, "UTM remakes".
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
usv="$(realpath "${1:-$root/build}")/bin/usv"
out="$(realpath -m "${2:-$root/config/charts/utm}")"
[ -x "$usv" ] || { echo "remake_charts_utm: $usv not found: build first" >&2; exit 1; }
for chart in "$root"/config/charts/*.yaml "$root"/config/charts/heldout/*.yaml; do
  grep -q '^  crs: EPSG:4326' "$chart" || continue
  region=$(awk '/^  west:/{w=$2} /^  east:/{e=$2} /^  south:/{s=$2} /^  north:/{n=$2}
                END{print w "/" e "/" s "/" n}' "$chart")
  cell=$(awk '/^resolution:/{print $2}' "$chart")
  sub=""
  [ "$(basename "$(dirname "$chart")")" = heldout ] && sub="heldout/"
  mkdir -p "$out/$sub"
  "$usv" chart make --region "$region" --cell "$cell" -o "$out/$sub$(basename "$chart")"
done
