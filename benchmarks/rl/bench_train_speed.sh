#!/usr/bin/env bash
# Training steps per second of every learner (CNN-PPO, PPO, DQN, SAC; the Experiment 1
# scene configs in config/train/), with and without the update phase, from real
# `usv train` runs: overall = env steps / wall time; without update = env steps / the
# time spent acting (rollout_s summed: env steps, observation encoding, network
# forward), as summary.json reports them. Each figure is the median of REPEATS runs.
#   benchmarks/rl/bench_train_speed.sh [BUILD_DIR] [STEPS] [REPEATS]
# STEPS: env steps per run (default 60000; 0 = each config's own total_steps, 3e5).
# DQN and SAC take no gradient step before learning_starts (5000 env steps), which
# raises their overall figure on short runs.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
bin="${1:-$root/build}/bin"
steps="${2:-60000}"
repeats="${3:-3}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
[ -x "$bin/usv" ] || { echo "bench_train_speed: $bin/usv missing" >&2; exit 1; }

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
steps_arg=()
[ "$steps" -gt 0 ] && steps_arg=(--steps "$steps")

printf '%-8s %-28s %9s %12s %16s %14s\n' learner config env_steps wall_s steps_per_s no_update_per_s
for learner in cnn_ppo ppo dqn sac; do
  config="$root/config/train/${learner}_zhoushan.yaml"
  for r in $(seq "$repeats"); do
    "$bin/usv" train --config "$config" "${steps_arg[@]}" --out "$work/run" > /dev/null 2>&1
    python3 - "$work/run/summary.json" >> "$work/$learner" <<'EOF'
import json, sys
s = json.load(open(sys.argv[1]))
steps = round(s["steps_per_second"] * s["wall_seconds"])
print(steps, s["wall_seconds"], s["steps_per_second"], s["rollout_steps_per_second"])
EOF
    rm -rf "$work/run"
  done
  col() { awk -v c="$1" '{ print $c }' "$work/$learner" | median; }
  printf '%-8s %-28s %9.0f %12.1f %16.0f %14.0f\n' "$learner" "$(basename "$config")" \
    "$(col 1)" "$(col 2)" "$(col 3)" "$(col 4)"
done
