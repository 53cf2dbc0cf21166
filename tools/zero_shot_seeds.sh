#!/usr/bin/env bash
# A learned planner over 3 training seeds on the held-out zero-shot suite, beside the
# classical planners on the same pairs:
#
#   tools/zero_shot_seeds.sh [BUILD_DIR] [OUT_DIR] [STEPS] [TRAIN_CONFIG] [PLANNER_KEYS] [SUITE]
#
# Trains TRAIN_CONFIG (default config/train/generalist_guided.yaml) with seeds 1, 2, 3 for
# STEPS env steps each (default: the config's; a seed whose OUT_DIR/seedS/model.safetensors
# exists is not trained again), runs config/suites/zero_shot.yaml with each model in the
# place of the generalists, and prints per knowledge mode the learned planner's success
# and mean path / optimum as mean ± sample std over the seeds, with A*, D* Lite and greedy
# (deterministic: the same for every seed) beside them, and SPL (success weighted by path
# length) of each. Writes OUT_DIR/seeds.md.
# PLANNER_KEYS, YAML lines, are added to each model's planner config: for example
# "route_unseen_land_cost: 32" for the guided models; the suites then go to
# OUT_DIR/seedS/suite_KEY and the table to OUT_DIR/seeds_KEY.md (KEY: the last line's key,
# or SEEDS_TAG from the environment when set, "" for none).
# EXTRA_PLANNERS="NAME=CONFIG ..." in the environment adds classical planners to the suite,
# their rows to the tables and their pairs to the pair-by-pair comparison.
# SUITE (default config/suites/zero_shot.yaml; also zero_shot_utm.yaml) names the suite, and
# SUITE_SEED=N in the environment replaces its pair seed (the README's "new pairs": 2); the
# suites and the table then carry the suite's name and seed (suite_KEY_utm_seed2, ...).
# Models trained elsewhere go in OUT_DIR/seedS/model.safetensors first (the generalists:
# models/ for seed 1, USV_TRAIN_SEED=S tools/train_generalists.sh for seeds 2 and 3).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(realpath "${1:-$root/build}")"
out="$(realpath -m "${2:-$root/runs/zero_shot_seeds}")"
steps="${3:-}"
config="$(realpath "${4:-$root/config/train/generalist_guided.yaml}")"
keys="${5:-}"
suite_file="$(realpath "${6:-$root/config/suites/zero_shot.yaml}")"
tag="${keys##*$'\n'}"; tag="${tag%%:*}"                  # the last key's name
tag="${SEEDS_TAG-$tag}"
suite_name="$(basename "$suite_file" .yaml)"
suite_name="${suite_name#zero_shot}"                       # "" or "_utm"
tag_suffix="${tag:+_$tag}${suite_name}${SUITE_SEED:+_seed$SUITE_SEED}"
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
      -e '/^  generalist_guided_fixed_price: /d' \
      -e "s|^  generalist_guided: .*|  learned: $planner|" \
      -e 's|^picture: .*|picture: learned|' ${SUITE_SEED:+-e "s|^seed: .*|seed: $SUITE_SEED|"} \
      "$suite_file" > "$dir/suite$tag_suffix.yaml"
  # EXTRA_PLANNERS: more classical planners beside the suite's ("NAME=CONFIG ...").
  for extra in ${EXTRA_PLANNERS:-}; do
    sed -i "/^planners:/a\\  ${extra%%=*}: $(realpath "${extra#*=}")" "$dir/suite$tag_suffix.yaml"
  done
  "$usv" suite --config "$dir/suite$tag_suffix.yaml" --out "$dir/suite$tag_suffix" > /dev/null
done
extra_names=""
for extra in ${EXTRA_PLANNERS:-}; do extra_names+="${extra%%=*} "; done
PYTHONPATH="$root/tools" python3 - "$out" "$config" "$tag_suffix" "$keys" "$suite_file" "${SUITE_SEED:-}" "$extra_names" <<'PY' | tee "$out/seeds$tag_suffix.md"
import statistics, sys
from seed_stats import Paired, Pooled, charts, episodes, format_p, load_results, mean_ci
out, config, tag_suffix, keys, suite_file, suite_seed, extra_names = sys.argv[1:8]
extra = tuple(extra_names.split())
SEEDS = (1, 2, 3)
suite = lambda seed: f"{out}/seed{seed}/suite{tag_suffix}"
runs = [load_results(suite(s)) for s in SEEDS]
def ms(xs):
    return f"{statistics.mean(xs):.1f} ± {statistics.stdev(xs):.1f}" if len(xs) > 1 else f"{xs[0]:.1f}"
def ms3(xs):
    return f"{statistics.mean(xs):.3f} ± {statistics.stdev(xs):.3f}"
pairs = f", pair seed {suite_seed}" if suite_seed else ""
print(f"Learned planner: {config}, seeds 1-3{', with ' + keys if keys else ''}; held-out charts of {suite_file}{pairs}\n")
print("| knowledge | planner | success % | mean path / optimum | SPL | collisions | timeouts |")
print("|---|---|---|---|---|---|---|")
for mode in ("known", "partial", "unknown"):
    for planner in ("astar", "dstar_lite", "dstar_lite_soft_chart", "dstar_lite_learned_chart", "greedy") + extra:
        x = Pooled(runs[0], mode, planner)
        print(f"| {mode} | {planner} | {x.success_percent:.1f} | {x.path_ratio:.3f} | {x.spl:.3f} "
              f"| {x.collisions} | {x.timeouts} |")
    stats = [Pooled(rows, mode, "learned") for rows in runs]
    print(f"| {mode} | **learned (3 seeds)** | {ms([x.success_percent for x in stats])} "
          f"| {ms3([x.path_ratio for x in stats])} | {ms3([x.spl for x in stats])} "
          f"| {'/'.join(str(x.collisions) for x in stats)} | {'/'.join(str(x.timeouts) for x in stats)} |")

# Pair by pair against D* Lite (as usv suite's baseline table): the pairs only one reached,
# McNemar's exact p, the mean path / optimum difference where both reached, and the mean SPL
# difference over all pairs (95 % CIs).
# "3 seeds" pools the seeds' episodes, each seed's paired with D* Lite's on the same pair.
names = charts(runs[0])
def mean_ci_text(d):
    return "{:+.3f} ± {:.3f}".format(*mean_ci(d)) if d else "–"
def paired(mine, theirs):
    pair = Paired(mine, theirs)
    return (f"{pair.only_mine}/{pair.only_theirs}, p {format_p(pair.p)}, {mean_ci_text(pair.path_differences)}, "
            f"SPL {mean_ci_text(pair.spl_differences)}")
print("\nLearned against D* Lite, pair by pair: pairs only the learned / only D* Lite reached, "
      "McNemar's exact p, path / optimum difference where both reached, SPL difference over all pairs "
      "(95 % CIs)\n")
print("| knowledge | against | seed 1 | seed 2 | seed 3 | 3 seeds pooled |")
print("|---|---|---|---|---|---|")
for mode in ("known", "partial", "unknown"):
    for base in ("dstar_lite", "dstar_lite_soft_chart", "dstar_lite_learned_chart") + extra:
        theirs = episodes(suite(1), names, mode, base)
        per_seed = [episodes(suite(s), names, mode, "learned") for s in SEEDS]
        pooled_pairs = paired(sum(per_seed, []), theirs * len(SEEDS))
        print(f"| {mode} | {base} | " + " | ".join(paired(m, theirs) for m in per_seed) + f" | {pooled_pairs} |")
PY
