#!/usr/bin/env bash
# usv chart make over a large region: the shoreline mask in one GMT run (as before tiles)
# against the default tiles, one run a core at once, in the same script; checks that the
# two charts are the same byte for byte and prints the times and their ratio.
#   benchmarks/chart_make/bench_chart_make.sh [BUILD_DIR] [REGION] [CELL_M]
# Default: the western and central Cyclades at 100 m (1810 x 1601 cells).
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
usv="${1:-$root/build}/bin/usv"
region="${2:-23.5/25.5/36.8/38.2}"
cell="${3:-100}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

run() {  # name, extra options...; prints seconds
  local name="$1"
  shift
  local start end
  start=$(date +%s.%N)
  if ! "$usv" chart make --region "$region" --cell "$cell" -o "$tmp/$name/chart.yaml" "$@" >"$tmp/$name.out" 2>"$tmp/$name.err"; then
    echo "usv chart make failed:" >&2
    cat "$tmp/$name.err" >&2
    return 1
  fi
  end=$(date +%s.%N)
  awk -v s="$start" -v e="$end" 'BEGIN { printf "%.1f", e - s }'
}

one=$(run one --tile-pixels 65536 --jobs 1)
tiles=$(run tiles)
echo "region $region, $cell m: $(sed 's/^wrote [^:]*: //' "$tmp/tiles.out")"
echo "one GMT run          : $one s"
echo "tiles, one a core    : $tiles s ($(nproc) cores)"
if cmp -s "$tmp/one/chart.png" "$tmp/tiles/chart.png"; then same="identical"; else same="DIFFERENT"; fi
awk -v a="$one" -v b="$tiles" -v same="$same" \
  'BEGIN { printf "ratio                : %.1fx faster; the two charts are %s\n", a / b, same }'
