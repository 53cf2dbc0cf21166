#!/usr/bin/env bash
# Decision latency of each learner in the planner node (p50, p99 of next_action:
# observation encoding + network forward + argmax), over DDS in the real graph, with
# A* and D* Lite in the same script as the classical baselines. CNN-PPO and the two
# generalists (guided: with the D* Lite route in the observation, its route cost of unseen
# charted land as shipped; guided_trust: the chart trusted) are the shipped models; the
# other learners get a short training run first (latency does not depend on how
# well a network is trained, only on its shape).
#   benchmarks/rl/bench_decision_latency.sh [BUILD_DIR] [EPISODES]
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
bin="${1:-$root/build}/bin"
episodes="${2:-40}"
work="$(mktemp -d)"
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; rm -rf "$work"; }
trap cleanup EXIT
scenario="$root/config/scenarios/zhoushan_random.yaml"

declare -A planner
planner[astar]="$root/config/planners/astar.yaml"
planner[cnn_ppo]="$root/config/planners/cnn_ppo.yaml"
planner[dstar_lite]="$root/config/planners/dstar_lite.yaml"
planner[generalist]="$root/config/planners/generalist.yaml"
planner[guided]="$root/config/planners/generalist_guided.yaml"
planner[guided_trust]="$root/config/planners/generalist_guided_trust_chart.yaml"
for learner in ppo dqn sac; do
  "$bin/usv" train --config "$root/config/train/${learner}_zhoushan_egocentric.yaml" --steps 6000 \
    --out "$work/$learner" >/dev/null 2>&1
  printf 'plugin: policy\nmodel: %s\ndeterministic: true\n' "$work/$learner/model.safetensors" > "$work/$learner.yaml"
  planner[$learner]="$work/$learner.yaml"
done

domain=$(( 150 + $$ % 80 ))
"$bin/usv_chart_node" --chart "$root/config/charts/zhoushan.yaml" --domain "$domain" >/dev/null 2>&1 & pids+=($!)
printf '%-8s %10s %10s %10s\n' learner decisions p50_us p99_us
for name in astar dstar_lite cnn_ppo generalist guided guided_trust ppo dqn sac; do
  "$bin/usv_planner_node" --planner-config "${planner[$name]}" --scenario "$scenario" --stats --domain "$domain" \
    > "$work/$name.out" 2>/dev/null &
  p=$!
  "$bin/usv_radar_sim_node" --scenario "$scenario" --episodes "$episodes" --domain "$domain" >/dev/null 2>&1
  kill -INT "$p"
  wait "$p" || true
  line=$(grep decision_stats "$work/$name.out")
  f() { sed -n "s/.*$1=\([0-9.]*\).*/\1/p" <<<"$line"; }
  printf '%-8s %10s %10s %10s\n' "$name" "$(f decisions)" "$(f p50_us)" "$(f p99_us)"
done
