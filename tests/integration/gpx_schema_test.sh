#!/usr/bin/env bash
# The GPX routes of usv eval --gpx (and of the logger, which writes the same text) validate
# against the GPX 1.1 schema, on a UTM chart, on a degree grid and across the antimeridian
# (where the GeoJSON path is cut at 180); a route the schema forbids
# is refused by the same check, so the check can fail. The schema is Topografix's gpx.xsd,
# which tools/install_deps.sh takes from Debian's pytrainer package.
set -u
bin="$1"
schema="${2:-/usr/local/share/usv-planning/gpx-1.1.xsd}"
share="$(cd "$(dirname "$0")/../.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
command -v xmllint >/dev/null || { echo "FAIL: xmllint missing: run tools/install_deps.sh (libxml2-utils)"; exit 1; }
[ -s "$schema" ] || { echo "FAIL: no GPX 1.1 schema at $schema: run tools/install_deps.sh"; exit 1; }

printf 'chart: %s/config/charts/degree/zhoushan.yaml\nepisodes: 4\nseed: 2\nstart_goal: {mode: random, min_separation_m: 3000}\n' \
  "$share" > "$tmp/degree.yaml"
for run in "utm:$share/config/scenarios/zhoushan_random.yaml:dstar_lite" "degree:$tmp/degree.yaml:astar"; do
  IFS=: read -r name scenario planner <<<"$run"
  out="$("$bin/usv" eval --planner "$planner" --scenario "$scenario" --episodes 4 --quiet --gpx "$tmp/$name.gpx" 2>&1)" ||
    { echo "FAIL: usv eval --gpx ($name): $out"; exit 1; }
  grep -q "<rtept " "$tmp/$name.gpx" || { echo "FAIL: $name.gpx has no route points"; exit 1; }
  check="$(xmllint --noout --schema "$schema" "$tmp/$name.gpx" 2>&1)" ||
    { echo "FAIL: $name.gpx does not validate against the GPX 1.1 schema: $check"; exit 1; }
done

# Across the antimeridian (Taveuni, Fiji): positions on both sides of 180 in one scenario,
# route points in [-180, 180) as the schema requires, and the GeoJSON path cut at 180
# into a MultiLineString (RFC 7946, 3.1.9).
out="$("$bin/usv" chart make --region 179.7/-179.7/-17.1/-16.6 --cell 200 -o "$tmp/taveuni.yaml" 2>&1)" ||
  { echo "FAIL: usv chart make across the antimeridian: $out"; exit 1; }
cat > "$tmp/across.yaml" <<SCENARIO
chart: $tmp/taveuni.yaml
episodes: 1
step_limit: 400
start_goal:
  mode: fixed
  pairs:
    - {start: {lat: -17.06, lon: 179.85}, goal: {lat: -16.8, lon: -179.75}}
SCENARIO
out="$("$bin/usv" eval --planner astar --scenario "$tmp/across.yaml" --quiet --gpx "$tmp/across.gpx" \
        --geojson "$tmp/across.geojson" --json "$tmp/across.json" 2>&1)" ||
  { echo "FAIL: usv eval across the antimeridian: $out"; exit 1; }
grep -q '"outcome": "goal"' "$tmp/across.json" || { echo "FAIL: A* did not reach the goal across the antimeridian"; exit 1; }
check="$(xmllint --noout --schema "$schema" "$tmp/across.gpx" 2>&1)" ||
  { echo "FAIL: across.gpx does not validate against the GPX 1.1 schema: $check"; exit 1; }
grep -q 'lon="-179' "$tmp/across.gpx" && grep -q 'lon="179' "$tmp/across.gpx" ||
  { echo "FAIL: across.gpx has no route points on both sides of 180"; exit 1; }
check="$(python3 - "$tmp/across.geojson" 2>&1 <<'PY'
import json, sys
geometry = json.load(open(sys.argv[1]))["features"][0]["geometry"]
assert geometry["type"] == "MultiLineString", geometry["type"]
west, east = geometry["coordinates"]
assert west[-1][0] == 180 and east[0][0] == -180 and west[-1][1] == east[0][1], (west[-1], east[0])
assert all(p[0] > 179 for p in west) and all(p[0] < -179 for p in east)
PY
)" || { echo "FAIL: the GeoJSON path across the antimeridian is not cut at 180: $check"; exit 1; }

# A route number must be a non-negative integer: the schema check refuses this one.
sed '0,/<number>[0-9]*<\/number>/s//<number>first<\/number>/' "$tmp/utm.gpx" > "$tmp/bad.gpx"
if xmllint --noout --schema "$schema" "$tmp/bad.gpx" >/dev/null 2>&1; then
  echo "FAIL: the schema check passed a route numbered 'first'"; exit 1
fi
echo "ok: usv eval's GPX validates against the GPX 1.1 schema on UTM and degree charts and across the antimeridian"
