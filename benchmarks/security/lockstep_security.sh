#!/usr/bin/env bash
# The lockstep loop (simulator <-> planner over DDS, A* on Zhoushan) with DDS Security off
# and on, same nodes, same seed, alternating runs; prints the simulator's steps/s of each
# run (its --stats loop_stats: the loop only, not discovery or the handshake) and the
# ratio of the medians.
#   benchmarks/security/lockstep_security.sh BIN [EPISODES] [REPEATS]
set -u
bin="$1"
episodes="${2:-40}"
repeats="${3:-3}"
share="$(cd "$(dirname "$0")/../.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
domain=$((60 + $$ % 40))
scenario="$share/config/scenarios/zhoushan_random.yaml"
"$bin/usv" security create-keystore "$tmp/ks" > /dev/null
"$bin/usv" security create-enclave "$tmp/ks" /usv/chart_node /usv/radar_sim_node /usv/planner_node > /dev/null

run() {  # MODE: prints steps_per_s
  local envs=()
  [ "$1" = on ] && envs=(ROS_SECURITY_ENABLE=true ROS_SECURITY_KEYSTORE="$tmp/ks" ROS_SECURITY_STRATEGY=Enforce)
  env "${envs[@]}" "$bin/usv_chart_node" --scenario "$scenario" --domain "$domain" > /dev/null 2>&1 &
  local chart=$!
  env "${envs[@]}" "$bin/usv_planner_node" --planner astar --scenario "$scenario" --domain "$domain" > /dev/null 2>&1 &
  local planner=$!
  env "${envs[@]}" "$bin/usv_radar_sim_node" --scenario "$scenario" --episodes "$episodes" --seed 1 --stats \
    --domain "$domain" 2> /dev/null | sed -n 's/.*steps_per_s=\([0-9.]*\).*/\1/p'
  kill -INT "$chart" "$planner" 2> /dev/null
  wait "$chart" "$planner" 2> /dev/null
}
off=()
on=()
for r in $(seq "$repeats"); do
  off+=("$(run off)")
  on+=("$(run on)")
  echo "repeat $r: off ${off[-1]} steps/s, on ${on[-1]} steps/s"
done
median() { printf '%s\n' "$@" | sort -g | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }
m_off=$(median "${off[@]}")
m_on=$(median "${on[@]}")
echo "lockstep $episodes episodes x $repeats: security off $m_off steps/s, on $m_on steps/s (medians), on/off $(awk -v a="$m_on" -v b="$m_off" 'BEGIN { printf "%.2f", a / b }')"
