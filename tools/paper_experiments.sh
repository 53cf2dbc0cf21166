#!/usr/bin/env bash
# The paper's Experiments 2, 3 and 4 (PAPER.md, "The experiments"), each run two ways:
# zero-shot (the trained model on the test scene as it is) and as the paper ran them
# (continued training on the test scene, `usv train --init-from`), beside the same
# training from fresh networks for as many steps and A* for reference.
#
#   tools/paper_experiments.sh EXPERIMENT [BUILD_DIR] [OUT_DIR] [STEPS]
#
#   2  new goal on the training chart: the shipped Experiment 1 model
#      (models/cnn_ppo_zhoushan.safetensors) on config/experiments/exp2_zhoushan_new_goal.yaml
#   3  a new chart: the same model on config/experiments/exp3_new_chart.yaml (hongkong)
#   4  trained on three charts (config/train/cnn_ppo_three_charts.yaml, 3e5 steps), tested
#      on a chart it did not train on, config/experiments/exp4_three_charts_test.yaml
#
# STEPS (default 100000) is the continued training. Every policy is run argmax (its one
# deterministic path) and sampled over 100 seeded episodes; the table gives the sampled
# success rate and mean return (the paper reports test average rewards) and whether the
# argmax path reaches the goal. A minute or two per experiment on 2 cores.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
experiment="${1:?usage: tools/paper_experiments.sh 2|3|4 [BUILD_DIR] [OUT_DIR] [STEPS]}"
build="$(realpath "${2:-$root/build}")"
out="$(realpath -m "${3:-$root/runs/paper_exp$experiment}")"
steps="${4:-100000}"
usv="$build/bin/usv"
[ -x "$usv" ] || { echo "paper_experiments: $usv not found: build first (tools/build.sh)" >&2; exit 1; }
exps="$root/config/experiments"
case "$experiment" in
  2) scene="$exps/exp2_zhoushan_new_goal.yaml"; base_model="$root/models/cnn_ppo_zhoushan.safetensors"
     settings="$root/models/cnn_ppo_zhoushan.yaml" ;;
  3) scene="$exps/exp3_new_chart.yaml"; base_model="$root/models/cnn_ppo_zhoushan.safetensors"
     settings="$root/models/cnn_ppo_zhoushan.yaml" ;;
  4) scene="$exps/exp4_three_charts_test.yaml"; base_model=""
     settings="$root/config/train/cnn_ppo_three_charts.yaml" ;;
  *) echo "paper_experiments: EXPERIMENT must be 2, 3 or 4, got '$experiment'" >&2; exit 2 ;;
esac
mkdir -p "$out"

if [ -z "$base_model" ]; then  # Experiment 4 trains its model first
  sed -e "s|^scenario: \.\./|scenario: $root/config/|" \
    "$root/config/train/cnn_ppo_three_charts.yaml" > "$out/three_charts_train.yaml"
  "$usv" train --config "$out/three_charts_train.yaml" --out "$out/three_charts" > "$out/three_charts.log"
  base_model="$out/three_charts/model.safetensors"
fi

# Training on the test scene: the model's own settings (network, PPO) on the test scene.
sed -e "s|^scenario: .*|scenario: $scene|" -e "s|^total_steps: .*|total_steps: $steps|" \
  "$settings" > "$out/test_scene_train.yaml"
"$usv" train --config "$out/test_scene_train.yaml" --init-from "$base_model" \
  --out "$out/continued" > "$out/continued.log"
"$usv" train --config "$out/test_scene_train.yaml" --out "$out/fresh" > "$out/fresh.log"

row() {  # row LABEL MODEL -> one Markdown row
  local label="$1" model="$2" stem
  stem="$(echo "$label" | tr -c 'a-zA-Z0-9\n' '_')"
  printf 'plugin: policy\nmodel: %s\ndeterministic: false\nseed: 1\n' "$model" > "$out/$stem.sampled.yaml"
  printf 'plugin: policy\nmodel: %s\ndeterministic: true\n' "$model" > "$out/$stem.argmax.yaml"
  "$usv" eval --scenario "$scene" --episodes 100 --quiet --json "$out/$stem.sampled.json" \
    --planner-config "$out/$stem.sampled.yaml" > /dev/null 2>> "$out/eval.log"
  "$usv" eval --scenario "$scene" --episodes 1 --quiet --json "$out/$stem.argmax.json" \
    --planner-config "$out/$stem.argmax.yaml" > /dev/null 2>> "$out/eval.log"
  python3 - "$out/$stem.sampled.json" "$out/$stem.argmax.json" "$label" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))["summary"]
a = json.load(open(sys.argv[2]))["summary"]
ratio = f"{s['mean_path_length_ratio']:.2f}" if s["goals"] else "–"
argmax = f"yes ({a['mean_path_length_ratio']:.2f})" if a["goals"] else "no"
print(f"| {sys.argv[3]} | {100 * s['success_rate']:.0f} % | {s['mean_return']:.1f} | {ratio} | {argmax} |")
PY
}

{
  echo "Experiment $experiment on $(basename "$scene"), continued and fresh training $steps steps:"
  echo
  echo "| policy | success, 100 sampled | mean return | path / A* (goals) | argmax reaches (path / A*) |"
  echo "|---|---|---|---|---|"
  row "zero-shot" "$base_model"
  row "continued training" "$out/continued/model.safetensors"
  row "fresh networks, same steps" "$out/fresh/model.safetensors"
  "$usv" eval --scenario "$scene" --episodes 1 --planner astar --quiet --json "$out/astar.json" > /dev/null 2>> "$out/eval.log"
  python3 - "$out/astar.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))["summary"]
print(f"| A* (knows the chart) | {100 * s['success_rate']:.0f} % | {s['mean_return']:.1f} | 1.00 | yes |")
PY
} | tee "$out/results.md"
