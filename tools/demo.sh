#!/usr/bin/env bash
# The main job on embedded defaults: installs, builds, then runs the demo graph
# (chart, radar simulator, planner, logger as four DDS processes) on the shipped
# Zhoushan chart. Results land in runs/demo/: episodes.csv/json, log.txt, paths.png and the
# paths in lat/lon as paths.geojson and paths.gpx.
# Extra arguments go to `usv launch`, e.g. planner:=$PWD/config/planners/astar.yaml
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/tools/build.sh"
out="${USV_DEMO_OUT:-$root/runs/demo}"
"$root/build/bin/usv" launch "$root/config/launch/demo.yaml" --out "$out" "$@"
echo "demo: results in $out (paths.png shows every episode's path)"
