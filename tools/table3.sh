#!/usr/bin/env bash
# The paper's Table 3 where sensing matters, with a zero-shot column:
#
#   tools/table3.sh [BUILD_DIR] [OUT_DIR]
#
# Trains config/experiments/table3_random_pairs.yaml (CNN-PPO, PPO without sensing, DQN,
# SAC; random pairs over hongkong, stockholm and sanjuan; 3 seeds) into OUT_DIR, then runs
# every model (argmax) on 100 random pairs of the unseen kornati chart and prints the
# experiment's table with the zero-shot success (mean ± std over seeds) beside it, and
# greedy and A* on the same pairs. Writes OUT_DIR/table3.md.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(realpath "${1:-$root/build}")"
out="$(realpath -m "${2:-$root/runs/table3}")"
usv="$build/bin/usv"
[ -x "$usv" ] || { echo "table3: $usv not found: build first (tools/build.sh)" >&2; exit 1; }
"$usv" train --experiment "$root/config/experiments/table3_random_pairs.yaml" --out "$out" > "$out.log"
scenario="$root/config/scenarios/kornati_random.yaml"
for dir in "$out"/*_seed*/; do
  name="$(basename "$dir")"
  printf 'plugin: policy\nmodel: %s\ndeterministic: true\n' "$dir/model.safetensors" > "$dir/planner.yaml"
  "$usv" eval --scenario "$scenario" --planner-config "$dir/planner.yaml" --episodes 100 --quiet \
    --json "$out/zero_shot_$name.json" > /dev/null
done
for p in greedy astar; do
  "$usv" eval --scenario "$scenario" --planner "$p" --episodes 100 --quiet --json "$out/zero_shot_$p.json" > /dev/null
done
python3 - "$out" <<'PY' | tee "$out/table3.md"
import glob, json, os, re, statistics, sys
out = sys.argv[1]
print(open(f"{out}/results.md").read().strip())
print("\nZero-shot on kornati (unseen; 100 random pairs 2-8 km apart, argmax):\n")
print("| learner | success % (mean ± std, 3 seeds) | per seed |")
print("|---|---|---|")
runs = {}
for f in sorted(glob.glob(f"{out}/zero_shot_*_seed*.json")):
    m = re.match(r"zero_shot_(.*)_seed(\d+)\.json", os.path.basename(f))
    runs.setdefault(m.group(1), []).append(100 * json.load(open(f))["summary"]["success_rate"])
for name, xs in runs.items():
    print(f"| {name} | {statistics.mean(xs):.1f} ± {statistics.stdev(xs):.1f} | {' / '.join(f'{x:.0f}' for x in xs)} |")
for p in ("greedy", "astar"):
    s = json.load(open(f"{out}/zero_shot_{p}.json"))["summary"]
    print(f"| {p} (classical) | {100 * s['success_rate']:.1f} | |")
PY
