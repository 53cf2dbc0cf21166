#!/usr/bin/env bash
# A learned planner over 3 training seeds on the held-out zero-shot suite, beside the
# classical planners on the same pairs:
#
#   tools/zero_shot_seeds.sh [BUILD_DIR] [OUT_DIR] [STEPS] [TRAIN_CONFIG] [PLANNER_KEYS]
#
# Trains TRAIN_CONFIG (default config/train/generalist_guided.yaml) with seeds 1, 2, 3 for
# STEPS env steps each (default: the config's; a seed whose OUT_DIR/seedS/model.safetensors
# exists is not trained again), runs config/suites/zero_shot.yaml with each model in the
# place of the generalists, and prints per knowledge mode the learned planner's success
# and mean path / optimum as mean ± sample std over the seeds, with A*, D* Lite and greedy
# (deterministic: the same for every seed) beside them. Writes OUT_DIR/seeds.md.
# PLANNER_KEYS, a YAML line, is added to each model's planner config: for example
# "route_unseen_land_cost: 32" (what config/planners/generalist_guided.yaml sets) for the
# guided models; the suites then go to OUT_DIR/seedS/suite_KEY and the table to
# OUT_DIR/seeds_KEY.md (KEY: the line's first word).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(realpath "${1:-$root/build}")"
out="$(realpath -m "${2:-$root/runs/zero_shot_seeds}")"
steps="${3:-}"
config="$(realpath "${4:-$root/config/train/generalist_guided.yaml}")"
keys="${5:-}"
tag="${keys%%:*}"
usv="$build/bin/usv"
[ -x "$usv" ] || { echo "zero_shot_seeds: $usv not found: build first (tools/build.sh)" >&2; exit 1; }
mkdir -p "$out"
for seed in 1 2 3; do
  dir="$out/seed$seed"
  if [ ! -f "$dir/model.safetensors" ]; then
    "$usv" train --config "$config" --seed "$seed" ${steps:+--steps "$steps"} --out "$dir"
  fi
  planner="$dir/planner${tag:+_$tag}.yaml"
  printf 'plugin: policy\nmodel: %s\ndeterministic: true\nshield: true\n%s\n' "$dir/model.safetensors" "$keys" > "$planner"
  # The shipped suite with this model as its only learned planner.
  sed -e "s|^  - \.\./|  - $root/config/|" -e "s|: \.\./planners/|: $root/config/planners/|" \
      -e '/^  generalist: /d' -e '/^  generalist_guided_trust_chart: /d' \
      -e "s|^  generalist_guided: .*|  learned: $planner|" \
      -e 's|^picture: .*|picture: learned|' "$root/config/suites/zero_shot.yaml" > "$dir/suite${tag:+_$tag}.yaml"
  "$usv" suite --config "$dir/suite${tag:+_$tag}.yaml" --out "$dir/suite${tag:+_$tag}" > /dev/null
done
python3 - "$out" "$config" "$tag" "$keys" <<'PY' | tee "$out/seeds${tag:+_$tag}.md"
import json, statistics, sys
out, config, tag, keys = sys.argv[1:5]
suite = "suite_" + tag if tag else "suite"
runs = [json.load(open(f"{out}/seed{s}/{suite}/results.json")) for s in (1, 2, 3)]
def pooled(rows, mode, planner):
    sel = [r for r in rows if r["knowledge"] == mode and r["planner"] == planner]
    n = sum(r["episodes"] for r in sel)
    goals = sum(round(r["success_rate"] * r["episodes"]) for r in sel)
    ratio = sum(r["mean_path_length_ratio"] * round(r["success_rate"] * r["episodes"]) for r in sel)
    return 100.0 * goals / n, (ratio / goals if goals else float("nan")), sum(r["collisions"] for r in sel), sum(r["timeouts"] for r in sel)
def ms(xs):
    return f"{statistics.mean(xs):.1f} ± {statistics.stdev(xs):.1f}" if len(xs) > 1 else f"{xs[0]:.1f}"
def ms3(xs):
    return f"{statistics.mean(xs):.3f} ± {statistics.stdev(xs):.3f}"
print(f"Learned planner: {config}, seeds 1-3{', with ' + keys if keys else ''}; held-out charts of config/suites/zero_shot.yaml\n")
print("| knowledge | planner | success % | mean path / optimum | collisions | timeouts |")
print("|---|---|---|---|---|---|")
for mode in ("known", "partial", "unknown"):
    for planner in ("astar", "dstar_lite", "dstar_lite_soft_chart", "greedy"):
        s, r, c, t = pooled(runs[0], mode, planner)
        print(f"| {mode} | {planner} | {s:.1f} | {r:.3f} | {c} | {t} |")
    stats = [pooled(rows, mode, "learned") for rows in runs]
    print(f"| {mode} | **learned (3 seeds)** | {ms([x[0] for x in stats])} | {ms3([x[1] for x in stats])} "
          f"| {'/'.join(str(x[2]) for x in stats)} | {'/'.join(str(x[3]) for x in stats)} |")
PY
