#!/usr/bin/env bash
# What publishing the planner's belief and route costs the lockstep loop: steps per second
# of the simulator <-> planner loop (separate processes) with usv_planner_node
# --publish-belief false and true, alternating ROUNDS times in this one script so both see
# the same machine load. Prints each run, the medians and their ratio (on / off), and what
# publishing costs the planner per step (its --stats: publish_stats p50/p99 beside the
# decision's), which a loaded machine disturbs less than the loop rate.
#   benchmarks/dds/bench_belief_publish.sh [BUILD_DIR] [EPISODES] [ROUNDS] [SCENARIO] [PLANNER]
# Defaults: 100 episodes, 3 rounds, kornati_partial (an outdated chart: the belief changes
# as the radar corrects it), D* Lite.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
bin="${1:-$root/build}/bin"
episodes="${2:-100}"
rounds="${3:-3}"
scenario="${4:-$root/config/scenarios/kornati_partial.yaml}"
planner="${5:-$root/config/planners/dstar_lite.yaml}"
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; }
trap 'cleanup; rm -f "$stats"' EXIT

stats="$(mktemp)"
run() {  # $1: true|false -> prints steps_per_s; the planner's stats go to $stats
  local domain=$(( 150 + ($$ + RANDOM) % 80 ))
  "$bin/usv_chart_node" --scenario "$scenario" --domain "$domain" >/dev/null 2>&1 & pids+=($!)
  local chart=$!
  "$bin/usv_planner_node" --planner-config "$planner" --scenario "$scenario" --domain "$domain" \
    --publish-belief "$1" --stats >"$stats" 2>/dev/null & pids+=($!)
  local planner_pid=$!
  local loop
  loop=$("$bin/usv_radar_sim_node" --scenario "$scenario" --episodes "$episodes" --stats \
    --domain "$domain" 2>/dev/null | grep loop_stats)
  kill -INT "$chart" "$planner_pid" 2>/dev/null || true
  wait "$chart" "$planner_pid" 2>/dev/null || true
  sed -n "s/^\(decision_stats\|publish_stats\)/  publish-belief $1: \1/p" "$stats" >&2
  sed -n 's/.*steps_per_s=\([0-9.]*\).*/\1/p' <<<"$loop"
}

off=() on=()
for ((r = 1; r <= rounds; ++r)); do
  off+=("$(run false)")
  on+=("$(run true)")
  echo "round $r: off ${off[-1]} steps/s, on ${on[-1]} steps/s"
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }
awk -v a="$(median "${on[@]}")" -v b="$(median "${off[@]}")" \
  'BEGIN { printf "median: off %.0f steps/s, on %.0f steps/s, on/off = %.2f\n", b, a, a / b }'
