#!/usr/bin/env bash
# Experiment 4 as a zero-shot test (PAPER.md, "generalisation"): does training on several
# charts help on a chart never seen in training?
#
#   tools/exp4_zero_shot.sh [BUILD_DIR] [OUT_DIR] [STEPS]
#
# Trains CNN-PPO (egocentric, config/train/cnn_ppo_three_charts.yaml) twice with the same
# seed and steps: on hongkong alone, and on hongkong + stockholm + sanjuan. Then runs both
# models, argmax and sampled, and A* for reference, on 100 random pairs of the unseen
# Kornati chart (config/scenarios/kornati_random.yaml), and prints a Markdown table.
# About 1 minute per training run on 2 idle cores.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(realpath "${1:-$root/build}")"
out="$(realpath -m "${2:-$root/runs/exp4_zero_shot}")"
steps="${3:-300000}"
usv="$build/bin/usv"
[ -x "$usv" ] || { echo "exp4_zero_shot: $usv not found: build first (tools/build.sh)" >&2; exit 1; }
mkdir -p "$out"

# The one-chart variant: the same training scenario with only its first chart.
scenarios="$root/config/scenarios"
sed -e "s|^charts:|chart: $scenarios/../charts/hongkong.yaml|" -e '/^  - \.\.\/charts\//d' \
  "$scenarios/three_charts_random.yaml" > "$out/one_chart_scenario.yaml"
sed -e "s|^scenario: .*|scenario: $out/one_chart_scenario.yaml|" \
  "$root/config/train/cnn_ppo_three_charts.yaml" > "$out/one_chart_train.yaml"
sed -e "s|^scenario: \.\./|scenario: $root/config/|" \
  "$root/config/train/cnn_ppo_three_charts.yaml" > "$out/three_charts_train.yaml"

evaluate() {  # evaluate LABEL FILE_STEM PLANNER_ARGS... -> one table row
  local label="$1" stem="$2"
  shift 2
  "$usv" eval --scenario "$scenarios/kornati_random.yaml" --episodes 100 --quiet \
    --json "$out/$stem.json" "$@" > /dev/null
  python3 - "$out/$stem.json" "$label" <<'EOF'
import json, sys
s = json.load(open(sys.argv[1]))["summary"]
print(f"| {sys.argv[2]} | {100 * s['success_rate']:.0f} % | {s['collisions']} | {s['timeouts']} "
      f"| {s['mean_path_length_ratio']:.3f} |")
EOF
}

rows=()
for run in one_chart three_charts; do
  "$usv" train --config "$out/${run}_train.yaml" --steps "$steps" --out "$out/$run"
  for mode in true false; do
    label="$run $([ "$mode" = true ] && echo argmax || echo sampled)"
    printf 'plugin: policy\nmodel: %s\ndeterministic: %s\nseed: 1\n' \
      "$out/$run/model.safetensors" "$mode" > "$out/${run}_${mode}_planner.yaml"
    rows+=("$(evaluate "$label" "${run}_$mode" --planner-config "$out/${run}_${mode}_planner.yaml")")
  done
done
rows+=("$(evaluate "A* (knows the chart)" astar --planner astar)")

{
  echo "Zero-shot on kornati (100 random pairs, seed 1), CNN-PPO trained for $steps steps:"
  echo
  echo "| planner | success | collisions | timeouts | path length / optimal (goals) |"
  echo "|---|---|---|---|---|"
  printf '%s\n' "${rows[@]}"
} | tee "$out/results.md"
