#!/usr/bin/env bash
# The GPX routes of usv eval --gpx (and of the logger, which writes the same text) validate
# against the GPX 1.1 schema, on a UTM chart and on a degree grid; a route the schema forbids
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

# A route number must be a non-negative integer: the schema check refuses this one.
sed '0,/<number>[0-9]*<\/number>/s//<number>first<\/number>/' "$tmp/utm.gpx" > "$tmp/bad.gpx"
if xmllint --noout --schema "$schema" "$tmp/bad.gpx" >/dev/null 2>&1; then
  echo "FAIL: the schema check passed a route numbered 'first'"; exit 1
fi
echo "ok: usv eval's GPX validates against the GPX 1.1 schema on UTM and degree charts"
