#!/usr/bin/env bash
# Remakes every shipped chart that is on a degree grid (crs EPSG:4326) on the UTM grid of
# its centre, with square cells of its nominal resolution, from the same GSHHG shoreline:
#
#   tools/remake_charts_utm.sh [BUILD_DIR] [OUT_DIR]     (default build, config/charts)
#
# OUT_DIR/NAME.yaml (+ .png) for config/charts/degree/NAME.yaml and OUT_DIR/heldout/NAME.yaml
# for config/charts/degree/heldout/NAME.yaml. This is how the shipped charts of config/charts/
# were made; the degree grids stay for the models and figures made on them
# (config/charts/README.md, "UTM charts and the degree grids before them").
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
usv="$(realpath "${1:-$root/build}")/bin/usv"
out="$(realpath -m "${2:-$root/config/charts}")"
[ -x "$usv" ] || { echo "remake_charts_utm: $usv not found: build first" >&2; exit 1; }
for chart in "$root"/config/charts/degree/*.yaml "$root"/config/charts/degree/heldout/*.yaml; do
  grep -q '^  crs: EPSG:4326' "$chart" || continue
  region=$(awk '/^  west:/{w=$2} /^  east:/{e=$2} /^  south:/{s=$2} /^  north:/{n=$2}
                END{print w "/" e "/" s "/" n}' "$chart")
  cell=$(awk '/^resolution:/{print $2}' "$chart")
  sub=""
  [ "$(basename "$(dirname "$chart")")" = heldout ] && sub="heldout/"
  mkdir -p "$out/$sub"
  "$usv" chart make --region "$region" --cell "$cell" -o "$out/$sub$(basename "$chart")"
done
