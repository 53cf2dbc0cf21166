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
python3 - "$out" "$config" "$tag_suffix" "$keys" "$suite_file" "${SUITE_SEED:-}" "$extra_names" <<'PY' | tee "$out/seeds$tag_suffix.md"
import json, math, statistics, sys
out, config, tag_suffix, keys, suite_file, suite_seed, extra_names = sys.argv[1:8]
extra = tuple(extra_names.split())
suite = "suite" + tag_suffix
runs = [json.load(open(f"{out}/seed{s}/{suite}/results.json")) for s in (1, 2, 3)]
def pooled(rows, mode, planner):
    sel = [r for r in rows if r["knowledge"] == mode and r["planner"] == planner]
    n = sum(r["episodes"] for r in sel)
    goals = sum(round(r["success_rate"] * r["episodes"]) for r in sel)
    ratio = sum(r["mean_path_length_ratio"] * round(r["success_rate"] * r["episodes"]) for r in sel)
    spl = sum(r["spl"] * r["episodes"] for r in sel) / n
    return (100.0 * goals / n, (ratio / goals if goals else float("nan")), sum(r["collisions"] for r in sel),
            sum(r["timeouts"] for r in sel), spl)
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
        s, r, c, t, spl = pooled(runs[0], mode, planner)
        print(f"| {mode} | {planner} | {s:.1f} | {r:.3f} | {spl:.3f} | {c} | {t} |")
    stats = [pooled(rows, mode, "learned") for rows in runs]
    print(f"| {mode} | **learned (3 seeds)** | {ms([x[0] for x in stats])} | {ms3([x[1] for x in stats])} "
          f"| {ms3([x[4] for x in stats])} | {'/'.join(str(x[2]) for x in stats)} | {'/'.join(str(x[3]) for x in stats)} |")

# Pair by pair against D* Lite (as usv suite's baseline table): the pairs only one reached,
# McNemar's exact p, the mean path / optimum difference where both reached, and the mean SPL
# difference over all pairs (95 % CIs).
# "3 seeds" pools the seeds' episodes, each seed's paired with D* Lite's on the same pair.
def results(seed, mode, planner):  # (reached, path / optimum, SPL term) per episode, charts in one order
    episodes = []
    for chart in sorted({r["chart"] for r in runs[0]}):
        run = json.load(open(f"{out}/seed{seed}/{suite}/runs/{chart}_{mode}_{planner}.json"))
        for e in run["episodes"]:
            reached = e["outcome"] == "goal" and e["optimal_length_m"] > 0
            episodes.append((reached, e["path_length_m"] / e["optimal_length_m"] if reached else 0.0,
                             e["optimal_length_m"] / max(e["path_length_m"], e["optimal_length_m"]) if reached else 0.0))
    return episodes
def mcnemar(b, c):
    n, k = b + c, min(b, c)
    return 1.0 if n == 0 else min(1.0, 2 * sum(math.comb(n, i) for i in range(k + 1)) / 2 ** n)
def paired(mine, theirs):
    only_mine = sum(a and not b for (a, _, _), (b, _, _) in zip(mine, theirs))
    only_theirs = sum(b and not a for (a, _, _), (b, _, _) in zip(mine, theirs))
    def mean_ci(d):
        ci = 1.96 * statistics.stdev(d) / math.sqrt(len(d)) if len(d) > 1 else 0.0
        return f"{statistics.mean(d):+.3f} ± {ci:.3f}" if d else "–"
    path = mean_ci([x - y for (a, x, _), (b, y, _) in zip(mine, theirs) if a and b])
    spl = mean_ci([x - y for (_, _, x), (_, _, y) in zip(mine, theirs)])
    p = mcnemar(only_mine, only_theirs)
    return f"{only_mine}/{only_theirs}, p {'< 0.001' if p < 0.001 else f'{p:.2f}'}, {path}, SPL {spl}"
print("\nLearned against D* Lite, pair by pair: pairs only the learned / only D* Lite reached, "
      "McNemar's exact p, path / optimum difference where both reached, SPL difference over all pairs "
      "(95 % CIs)\n")
print("| knowledge | against | seed 1 | seed 2 | seed 3 | 3 seeds pooled |")
print("|---|---|---|---|---|---|")
for mode in ("known", "partial", "unknown"):
    for base in ("dstar_lite", "dstar_lite_soft_chart", "dstar_lite_learned_chart") + extra:
        theirs = results(1, mode, base)
        per_seed = [results(s, mode, "learned") for s in (1, 2, 3)]
        pooled_pairs = paired(sum(per_seed, []), theirs * 3)
        print(f"| {mode} | {base} | " + " | ".join(paired(m, theirs) for m in per_seed) + f" | {pooled_pairs} |")
PY
