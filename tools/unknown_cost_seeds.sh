#!/usr/bin/env bash
# The route's price of unknown cells (RouteCosts::unknown, docs/generalisation.md, "Unknown cells at a price")
# on the held-out pair sets, over the 3 training seeds of the pure generalist, in one command:
#
#   tools/unknown_cost_seeds.sh [BUILD_DIR] [OUT_DIR]
#
# The price of config/train/generalist_unknown_cost.yaml (2, where tools/tune_unknown_cost.sh
# found D* Lite's mean path shortest on the training charts) is given (1) to the shipped pure
# models as they are (zero-shot: route_unknown_cost in the planner config) and (2) to models
# continued for 3e6 steps with it by that config from each seed's shipped model (~13 min per
# seed on an idle core; trained, or resumed, when OUT_DIR/tuned/seedS/model.safetensors is
# missing), each beside D* Lite with the same price (dstar_lite_unknown_2) and the suites' own
# planners, on the five pair sets of tools/generalist_seeds.sh; and the shipped config (price 1)
# on the same pairs. Tables: OUT_DIR/{shipped,zero_shot,tuned}/seeds*.md.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(realpath "${1:-$root/build}")"
out="$(realpath -m "${2:-$root/runs/unknown_cost_seeds}")"
train_config="$root/config/train/generalist_unknown_cost.yaml"
cost="$(sed -n 's/^  route_unknown_cost: *\([0-9.]*\).*/\1/p' "$train_config")"
[ -n "$cost" ] || { echo "unknown_cost_seeds: no route_unknown_cost in $train_config" >&2; exit 1; }
usv="$build/bin/usv"
[ -x "$usv" ] || { echo "unknown_cost_seeds: $usv not found: build first (tools/build.sh)" >&2; exit 1; }
mkdir -p "$out/shipped" "$out/zero_shot" "$out/tuned"
printf 'plugin: dstar_lite\nunknown_cost: %s\n' "$cost" > "$out/dstar_lite_unknown.yaml"
export EXTRA_PLANNERS="dstar_lite_unknown_$cost=$out/dstar_lite_unknown.yaml"
limit="$(sed -n 's/^revisit_limit: *\([0-9]*\).*/\1/p' "$root/config/planners/generalist.yaml")"

shipped() {  # SEED: the shipped pure model of that training seed
  if [ "$1" = 1 ]; then echo "$root/models/generalist.safetensors"
  else echo "$root/models/seeds/generalist_seed$1.safetensors"; fi
}
. "$root/tools/held_out_pair_sets.sh"
five_sets() {  # DIR KEYS
  on_held_out_pair_sets "$root" "$build" "$1" "$root/config/train/generalist_long.yaml" "$2"
}

for seed in 1 2 3; do
  mkdir -p "$out/zero_shot/seed$seed" "$out/shipped/seed$seed"
  cp "$(shipped "$seed")" "$out/zero_shot/seed$seed/model.safetensors"
  cp "$(shipped "$seed")" "$out/shipped/seed$seed/model.safetensors"
  tuned="$out/tuned/seed$seed"
  if [ ! -f "$tuned/model.safetensors" ]; then
    resume=()
    [ -f "$tuned/checkpoint.safetensors" ] && resume=(--resume "$tuned")
    "$usv" train --config "$train_config" --init-from "$(shipped "$seed")" \
      --seed "$seed" --checkpoint-every 500000 --out "$tuned" "${resume[@]}"
  fi
done
five_sets "$out/shipped" "revisit_limit: $limit"
five_sets "$out/zero_shot" "revisit_limit: $limit"$'\n'"route_unknown_cost: $cost"
five_sets "$out/tuned" "revisit_limit: $limit"
# One table: unknown mode, pooled over the seeds, D* Lite with and without the price beside.
python3 - "$out" "$cost" <<'PY' | tee "$out/summary.md"
import json, statistics, sys
out, cost = sys.argv[1], sys.argv[2]
sets = [("seed-1 pairs", ""), ("new pairs", "_seed2"), ("UTM grids", "_utm"), ("fresh coasts", "_fresh"),
        ("outside check", "_outside")]
variants = [("shipped", "shipped", "_revisit_limit"), (f"zero-shot, price {cost}", "zero_shot", "_route_unknown_cost"),
            (f"continued with price {cost}", "tuned", "_revisit_limit")]
def pooled(rows, planner):
    sel = [r for r in rows if r["knowledge"] == "unknown" and r["planner"] == planner]
    n = sum(r["episodes"] for r in sel)
    goals = sum(round(r["success_rate"] * r["episodes"]) for r in sel)
    path = sum(r["mean_path_length_ratio"] * round(r["success_rate"] * r["episodes"]) for r in sel) / goals
    spl = sum(r["spl"] * r["episodes"] for r in sel) / n
    return 100.0 * goals / n, path, spl
def fmt(x): return f"{x[0]:.1f} % / {x[1]:.3f} / {x[2]:.3f}"
def fmt3(xs):
    m = [statistics.mean(v) for v in zip(*xs)]
    return f"{m[0]:.1f} % / {m[1]:.3f} / {m[2]:.3f}"
print(f"| unknown mode: success / path ÷ opt / SPL | D* Lite | D* Lite, price {cost} | "
      + " | ".join(f"pure, {v[0]} (3 seeds)" for v in variants) + " |")
print("|---|---|---|" + "---|" * len(variants))
for name, sfx in sets:
    base = json.load(open(f"{out}/zero_shot/seed1/suite_route_unknown_cost{sfx}/results.json"))
    cells = [fmt(pooled(base, "dstar_lite")), fmt(pooled(base, f"dstar_lite_unknown_{cost}"))]
    for _, d, tag in variants:
        cells.append(fmt3([pooled(json.load(open(f"{out}/{d}/seed{s}/suite{tag}{sfx}/results.json")), "learned")
                           for s in (1, 2, 3)]))
    print(f"| {name} | " + " | ".join(cells) + " |")
PY
echo "unknown_cost_seeds: tables in $out/{shipped,zero_shot,tuned}/seeds*.md"
