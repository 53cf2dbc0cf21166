#!/usr/bin/env bash
# Decision latency of each learner in the planner node (p50, p99 of next_action:
# observation encoding + network forward + argmax), over DDS in the real graph, with
# A* and D* Lite in the same script as the classical baselines. CNN-PPO and the two
# generalists (guided: with the D* Lite route in the observation, its route cost of unseen
# charted land as shipped; guided_trust: the chart trusted) are the shipped models; the
# other learners get a short training run first (latency does not depend on how
# well a network is trained, only on its shape). Then the D* Lite and guided variants in
# partial mode on the held-out Broughton and kornati charts, where the route's repairs are largest.
# after_us: p99 of Planner::after_action() (the route's deferred repricing), which no
# decision waits for as long as scans come further apart than the two together.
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
# measure NAME SCENARIO TAG: the planner NAME in the graph of SCENARIO (its chart node already
# up), one line of decisions, p50 and p99 from the planner node's --stats.
measure() {
  local name="$1" scn="$2" out="$work/$1.$3.out" p line after
  "$bin/usv_planner_node" --planner-config "${planner[$name]}" --scenario "$scn" --stats --domain "$domain" \
    > "$out" 2>/dev/null &
  p=$!
  "$bin/usv_radar_sim_node" --scenario "$scn" --episodes "$episodes" --domain "$domain" >/dev/null 2>&1
  kill -INT "$p"
  wait "$p" || true
  line=$(grep decision_stats "$out")
  after=$(grep after_action_stats "$out")
  f() { sed -n "s/.*$1=\([0-9.]*\).*/\1/p" <<<"$line"; }
  printf '%-15s %10s %10s %10s %10s\n' "$name" "$(f decisions)" "$(f p50_us)" "$(f p99_us)" \
    "$(line=$after f p99_us)"
}

"$bin/usv_chart_node" --chart "$root/config/charts/zhoushan.yaml" --domain "$domain" >/dev/null 2>&1 & pids+=($!)
printf '%-15s %10s %10s %10s %10s\n' learner decisions p50_us p99_us after_us
for name in astar dstar_lite cnn_ppo generalist guided guided_trust ppo dqn sac; do
  measure "$name" "$scenario" known
done
kill -INT "${pids[0]}"; wait "${pids[0]}" || true; pids=()

# The same in partial mode on a held-out chart (Broughton, 250 m cells, the outside check's
# perturbations): where an outdated chart proves wrong, the guided route learning the chart's
# trust reprices whole classes of charted land, and each repricing repairs much of the route.
partial="$work/broughton_partial.yaml"
sed "s|^chart: \.\./\.\./|chart: $root/config/|" "$root/config/scenarios/heldout_utm/broughton_random.yaml" > "$partial"
sed -n '/mode: partial/,/}/p' "$root/config/suites/zero_shot_outside.yaml" | sed '1s/^  - /knowledge: /' >> "$partial"
planner[guided_fixed]="$root/config/planners/generalist_guided_fixed_price.yaml"
planner[dstar_learned]="$root/config/planners/dstar_lite_learned_chart.yaml"
# The same two with the repricing before the move (guided_exact) or after it (dstar_deferred):
# route_defer_repricing / defer_repricing, docs/generalisation.md, "Deciding before learning".
sed "s|^model: \.\./\.\./|model: $root/|" "${planner[guided]}" | grep -v '^route_defer_repricing:' > "$work/guided_exact.yaml"
echo "route_defer_repricing: false" >> "$work/guided_exact.yaml"
planner[guided_exact]="$work/guided_exact.yaml"
{ cat "${planner[dstar_learned]}"; echo "defer_repricing: true"; } > "$work/dstar_deferred.yaml"
planner[dstar_deferred]="$work/dstar_deferred.yaml"
"$bin/usv_chart_node" --scenario "$partial" --domain "$domain" >/dev/null 2>&1 & pids+=($!)
echo "partial mode, held-out Broughton (after_us: the p99 of the work each planner does once its move is out):"
for name in dstar_lite dstar_learned dstar_deferred guided guided_exact guided_fixed guided_trust; do
  measure "$name" "$partial" partial
done
kill -INT "${pids[0]}"; wait "${pids[0]}" || true; pids=()

# And on kornati's maze (held-out, config/scenarios/kornati_partial.yaml), where the learned
# price sends routes through more unseen charted land, and each scan that shows it land
# repairs them before the move.
kornati="$root/config/scenarios/kornati_partial.yaml"
"$bin/usv_chart_node" --scenario "$kornati" --domain "$domain" >/dev/null 2>&1 & pids+=($!)
echo "partial mode, held-out kornati:"
for name in dstar_lite dstar_learned dstar_deferred guided guided_exact guided_fixed guided_trust; do
  measure "$name" "$kornati" partial_kornati
done
