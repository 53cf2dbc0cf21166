#!/usr/bin/env bash
# usv chart import at the command line, on files made here with ogr2ogr and GDAL:
# GeoJSON -> GeoPackage and Shapefile through ogr2ogr, imported, read back by usv chart
# info; bad input exits non-zero naming the input; a scenario's no-go zone is land on the
# true chart (usv eval refuses a start inside it) and usv chart render draws it.
set -u
bin="$1"
share="$(cd "$(dirname "$0")/../.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/lib.sh"  # expect_error, and $fails and $pass at 0

# Here a check runs a command (lib.sh's check evaluates a condition).
check() {  # check "what" command...: must exit 0
  local what="$1"
  shift
  if ! out="$(timeout 60 "$@" 2>&1)"; then
    echo "FAIL: $what: $out" | head -5
    fails=$((fails + 1))
  else
    pass=$((pass + 1))
  fi
}

# An island (10.02-10.03 E) and a harbour wall (10.04-10.05 E) off 10 E, 59 N, and the
# chart's limits as a line layer.
cat > "$tmp/island.geojson" <<'JSON'
{"type": "FeatureCollection", "features": [
 {"type": "Feature", "properties": {"name": "island"}, "geometry": {"type": "Polygon",
  "coordinates": [[[10.02, 59.005], [10.03, 59.005], [10.03, 59.015], [10.02, 59.015], [10.02, 59.005]]]}},
 {"type": "Feature", "properties": {"name": "wall"}, "geometry": {"type": "Polygon",
  "coordinates": [[[10.04, 59.005], [10.05, 59.005], [10.05, 59.015], [10.04, 59.015], [10.04, 59.005]]]}}]}
JSON
cat > "$tmp/limits.geojson" <<'JSON'
{"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {}, "geometry":
  {"type": "LineString", "coordinates": [[10.0, 59.0], [10.06, 59.0], [10.06, 59.02], [10.0, 59.02], [10.0, 59.0]]}}]}
JSON
check "ogr2ogr GeoJSON to GeoPackage" ogr2ogr -f GPKG "$tmp/coast.gpkg" "$tmp/island.geojson" -nln land
check "ogr2ogr adds a layer" ogr2ogr -update -f GPKG "$tmp/coast.gpkg" "$tmp/limits.geojson" -nln limits
check "ogr2ogr GeoJSON to Shapefile" ogr2ogr -f "ESRI Shapefile" "$tmp/island.shp" "$tmp/island.geojson"

check "import a GeoPackage" "$bin/usv" chart import "$tmp/coast.gpkg" --cell 25 -o "$tmp/gpkg.yaml"
info="$("$bin/usv" chart info "$tmp/gpkg.yaml" 2>&1)"
if grep -qF "EPSG:32632" <<<"$info"; then pass=$((pass + 1)); else echo "FAIL: chart info of the import: $info"; fails=$((fails + 1)); fi
check "import a Shapefile with a bbox" "$bin/usv" chart import "$tmp/island.shp" --cell 25 --bbox 10.0,59.0,10.06,59.02 -o "$tmp/shp.yaml"
check "import GeoJSON one layer" "$bin/usv" chart import "$tmp/coast.gpkg" --layer land --cell 25 -o "$tmp/land.yaml"
# The GeoPackage and the Shapefile over the same box: the same land share within a point.
share_of() { "$bin/usv" chart info --json "$1" | grep -o '"water_share": [0-9.]*' | grep -o '[0-9.]*$'; }
a="$(share_of "$tmp/gpkg.yaml")"
b="$(share_of "$tmp/shp.yaml")"
if awk -v a="$a" -v b="$b" 'BEGIN { exit !(a > 0.5 && a < 0.95 && (a - b < 0.01 && b - a < 0.01)) }'; then
  pass=$((pass + 1))
else
  echo "FAIL: water shares of the GeoPackage ($a) and Shapefile ($b) imports differ or are implausible"
  fails=$((fails + 1))
fi

# GMT's netCDF land mask of the paper's Zhoushan region (no CRS, CF lon/lat axes), as
# config/charts/README.md makes it, imported over a box inside it: the same UTM grid and
# water as usv chart make over that box (GSHHG sampled there directly).
if command -v gmt >/dev/null; then
  (cd "$tmp" && gmt grdlandmask -R122.106833/122.286833/29.817667/29.893333 -I102e -r -Df -N0/1 -Gmask.nc) >/dev/null 2>&1
  check "import a netCDF mask" "$bin/usv" chart import "$tmp/mask.nc" --cell 102 --bbox 122.12,29.83,122.27,29.88 -o "$tmp/nc.yaml"
  check "make the same box" "$bin/usv" chart make --region 122.12/122.27/29.83/29.88 --cell 102 -o "$tmp/made.yaml"
  a="$(share_of "$tmp/nc.yaml")"
  b="$(share_of "$tmp/made.yaml")"
  if awk -v a="$a" -v b="$b" 'BEGIN { exit !(a > 0.5 && a - b < 0.005 && b - a < 0.005) }'; then
    pass=$((pass + 1))
  else
    echo "FAIL: water share of the imported netCDF mask ($a) is not usv chart make's ($b)"
    fails=$((fails + 1))
  fi
fi

printf 'not a chart\n' > "$tmp/junk.tif"
expect_error "a file GDAL cannot open" "junk.tif: GDAL cannot open it" "$bin/usv" chart import "$tmp/junk.tif" -o "$tmp/x.yaml"
expect_error "a layer that does not exist" 'coast.gpkg: no layer named "harbour" (layers: land, limits)' \
  "$bin/usv" chart import "$tmp/coast.gpkg" --layer harbour -o "$tmp/x.yaml"
expect_error "a bbox outside the data" "coast.gpkg: --bbox 20,59,21,60 lies outside the data" \
  "$bin/usv" chart import "$tmp/coast.gpkg" --bbox 20,59,21,60 -o "$tmp/x.yaml"
expect_error "a bbox across the antimeridian, far from the data" "coast.gpkg: --bbox 179,59,181,60 lies outside the data" \
  "$bin/usv" chart import "$tmp/coast.gpkg" --bbox 179,59,-179,60 -o "$tmp/x.yaml"
expect_error "a bbox with west east of east" "west (20) must be less than east (10); a box across the antimeridian is written" \
  "$bin/usv" chart import "$tmp/coast.gpkg" --bbox 20,59,10,60 -o "$tmp/x.yaml"
expect_error "a bbox at a pole" "UTM covers 80°S to 84°N" \
  "$bin/usv" chart import "$tmp/coast.gpkg" --bbox 10,85,11,90 -o "$tmp/x.yaml"
expect_error "a bbox of every longitude (made a chart 2,300 km wide)" "coast.gpkg: box -180,-80,180,80 (W,S,E,N): the region -180/180/-80/80 spans 360° of longitude; one UTM grid holds at most 30°" \
  "$bin/usv" chart import "$tmp/coast.gpkg" --bbox -180,-80,180,80 -o "$tmp/x.yaml"
expect_error "a huge grid" "cells a side (choose a larger cell)" \
  "$bin/usv" chart import "$tmp/coast.gpkg" --cell 0.5 -o "$tmp/x.yaml"
# With the side limit lifted, the whole grid is still bounded by what load_chart reads (a 1 mm
# cell asked GDAL for 10^11 cells, got none, and crashed).
expect_error "a huge grid under a huge --max-cells (crashed)" "cells; a chart may have at most 67108864 cells (8192 x 8192; choose a larger cell)" \
  "$bin/usv" chart import "$tmp/coast.gpkg" --cell 0.001 --max-cells 2000000000 -o "$tmp/x.yaml"
expect_error "an empty grid" "(choose a smaller cell)" \
  "$bin/usv" chart import "$tmp/coast.gpkg" --cell 5000 -o "$tmp/x.yaml"
expect_error "a draft on a vector file" "--draft needs depth areas" \
  "$bin/usv" chart import "$tmp/coast.gpkg" --draft 3 -o "$tmp/x.yaml"
# Paths the file system refuses: a name over NAME_MAX (255 bytes) was an escaping
# filesystem_error; a path through a file is not there.
long_name="$(printf 's%.0s' $(seq 300)).tif"
expect_error "a source name too long for the file system" "$tmp/$long_name: cannot be looked up: File name too long" \
  "$bin/usv" chart import "$tmp/$long_name" -o "$tmp/x.yaml"
expect_error "a source path through a file" "$tmp/junk.tif/c.tif: no such file" \
  "$bin/usv" chart import "$tmp/junk.tif/c.tif" -o "$tmp/x.yaml"

# A no-go zone over open water between the island and the wall (10.032-10.038 E).
cat > "$tmp/zone.yaml" <<YAML
chart: $tmp/gpkg.yaml
no_go_zones:
  - name: anchorage
    polygon: [{lat: 59.006, lon: 10.032}, {lat: 59.006, lon: 10.038}, {lat: 59.014, lon: 10.038}, {lat: 59.014, lon: 10.032}]
start_goal:
  mode: fixed
  pairs: [{start: {lat: 59.01, lon: 10.035}, goal: {lat: 59.01, lon: 10.01}}]
YAML
expect_error "a start inside a no-go zone is on land on the true chart" "is on land" \
  "$bin/usv" eval --planner astar --scenario "$tmp/zone.yaml" --episodes 1 --quiet
sed 's/lat: 59.01, lon: 10.035/lat: 59.01, lon: 10.055/' "$tmp/zone.yaml" > "$tmp/zone_ok.yaml"
check "a start outside the zone plans" "$bin/usv" eval --planner astar --scenario "$tmp/zone_ok.yaml" --episodes 1 --quiet
check "render draws the zone" "$bin/usv" chart render "$tmp/gpkg.yaml" --scenario "$tmp/zone.yaml" -o "$tmp/zone.png"
check "render without it" "$bin/usv" chart render "$tmp/gpkg.yaml" -o "$tmp/plain.png"
if [ -f "$tmp/zone.png" ] && ! cmp -s "$tmp/zone.png" "$tmp/plain.png"; then pass=$((pass + 1)); else echo "FAIL: the zone is not in the picture"; fails=$((fails + 1)); fi
printf 'chart: %s/config/charts/zhoushan.yaml\nno_go_zones: [{polygon: [[0, 0], [1000, 0]]}]\n' "$share" > "$tmp/short.yaml"
expect_error "a zone of two vertices" "no_go_zones[0].polygon: a zone needs at least 3 vertices" \
  "$bin/usv" eval --planner astar --scenario "$tmp/short.yaml"

echo "chart import CLI: $pass passed, $fails failed"
[ "$fails" -eq 0 ]
