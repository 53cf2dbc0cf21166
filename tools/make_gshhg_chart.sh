#!/usr/bin/env bash
# Makes one real chart on a grid in degrees from the GSHHG full-resolution shoreline, the way
# the degree grids of config/charts/degree/ were made (see config/charts/README.md). New charts
# should be UTM ones, with square cells: `usv chart make` (this script stays for those grids).
#
#   tools/make_gshhg_chart.sh REGION CELL_M NAME OUTDIR
#   tools/make_gshhg_chart.sh 5.6/6.2/56.35/56.65 250 mull /tmp/charts   # west longitudes negative: -6.2/-5.6/...
#
# REGION is W/E/S/N in degrees (west and south negative). CELL_M is the cell size in metres
# at the region's centre latitude: the increments given to GMT are in degrees, dy = CELL_M /
# 111195 (a degree of latitude on the mean Earth sphere) and dx = dy / cos(centre latitude),
# each then adjusted so that a whole number of cells fills the region exactly.
# Writes OUTDIR/NAME.png (white = water, black = land, row 0 the northern edge) and
# OUTDIR/NAME.yaml (map_server keys as in config/charts/degree/kornati.yaml, plus a geo block),
# and prints the grid size and the share of land.
#
# Needs the Debian packages gmt, gmt-gshhg-full and gdal-bin.
set -euo pipefail
if [ $# -ne 4 ]; then
  sed -n '2,16p' "$0" >&2
  exit 2
fi
region="$1" cell_m="$2" name="$3" outdir="$4"
for tool in gmt gdal_translate; do
  command -v "$tool" >/dev/null || { echo "make_gshhg_chart: $tool not found (apt-get install gmt gmt-gshhg-full gdal-bin)" >&2; exit 1; }
done
IFS=/ read -r west east south north <<<"$region"
[ -n "${north:-}" ] || { echo "make_gshhg_chart: REGION must be W/E/S/N, got \"$region\"" >&2; exit 2; }

# Increments in degrees and the grid size: a whole number of ~CELL_M cells.
read -r nx ny dx dy <<<"$(awk -v w="$west" -v e="$east" -v s="$south" -v n="$north" -v c="$cell_m" 'BEGIN {
  if (!(e > w) || !(n > s) || !(c > 0)) { print "bad"; exit }
  pi = atan2(0, -1); lat = (s + n) / 2 * pi / 180
  dy = c / 111195.0; dx = dy / cos(lat)
  nx = int((e - w) / dx + 0.5); ny = int((n - s) / dy + 0.5)
  printf "%d %d %.12f %.12f\n", nx, ny, (e - w) / nx, (n - s) / ny }')"
[ "$nx" != bad ] || { echo "make_gshhg_chart: need W < E, S < N and CELL_M > 0, got $region $cell_m" >&2; exit 2; }

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$outdir"
outdir="$(cd "$outdir" && pwd)"
cd "$tmp"  # GMT leaves a gmt.history in its working folder
gmt grdlandmask -R"$west/$east/$south/$north" -I"$dx/$dy" -r -Df -N0/1 -G"$tmp/mask.nc"
gdal_translate -q --config GDAL_PAM_ENABLED NO -a_nodata none -of PNG -ot Byte -scale 0 1 255 0 "$tmp/mask.nc" "$outdir/$name.png"

# Size and land share as GMT sees the mask (1 = land).
read -r gx gy land <<<"$(gmt grdinfo -C -L2 "$tmp/mask.nc" | awk '{ print $10, $11, $12 }')"
[ "$gx" = "$nx" ] && [ "$gy" = "$ny" ] || { echo "make_gshhg_chart: GMT made $gx x $gy cells, expected $nx x $ny" >&2; exit 1; }

cat >"$outdir/$name.yaml" <<EOF
# GSHHG 2.3.7 full-resolution shoreline rasterized with gmt grdlandmask (pixel registration),
# made by tools/make_gshhg_chart.sh $region $cell_m $name DIR.
image: $name.png
resolution: $cell_m        # metres per cell (approximate, at the chart's centre latitude)
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:4326
  west: $west
  east: $east
  south: $south
  north: $north
  width: $nx
  height: $ny
EOF
awk -v n="$name" -v x="$nx" -v y="$ny" -v l="$land" 'BEGIN { printf "%s: %d x %d cells, land %.1f %%, water %.1f %%\n", n, x, y, 100 * l, 100 * (1 - l) }'
