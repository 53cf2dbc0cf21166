#!/usr/bin/env bash
# Closed loop over DDS: steps per second and per-step latency of the lockstep
# simulator <-> planner loop (separate processes, A* planner, Zhoushan chart),
# beside a bare two-process Fast DDS reliable ping-pong of the radar-scan message
# run in the same script. Prints both and their ratio.
#   benchmarks/dds/bench_closed_loop.sh [BUILD_DIR] [EPISODES]
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
bin="${1:-$root/build}/bin"
episodes="${2:-200}"
domain=$(( 150 + $$ % 80 ))
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; }
trap cleanup EXIT

"$bin/bench_dds_pingpong" --role pong --domain "$domain" & pids+=($!)
ping=$("$bin/bench_dds_pingpong" --role ping --domain "$domain" --count 20000 | grep pingpong_stats)

scenario="$root/config/scenarios/zhoushan_random.yaml"
"$bin/usv_chart_node" --chart "$root/config/charts/zhoushan.yaml" --domain "$domain" >/dev/null 2>&1 & pids+=($!)
"$bin/usv_planner_node" --planner astar --scenario "$scenario" --domain "$domain" >/dev/null 2>&1 & pids+=($!)
loop=$("$bin/usv_radar_sim_node" --scenario "$scenario" --episodes "$episodes" --stats --domain "$domain" 2>/dev/null | grep loop_stats)

echo "bare ping-pong : $ping"
echo "lockstep loop  : $loop"
field() { sed -n "s/.*$1=\([0-9.]*\).*/\1/p" <<<"$2"; }
awk -v a="$(field steps_per_s "$loop")" -v b="$(field round_trips_per_s "$ping")" \
  'BEGIN { printf "ratio          : loop %.0f steps/s / ping-pong %.0f round trips/s = %.2f\n", a, b, a / b }'
