#!/usr/bin/env bash
# usv suite end to end: two planners and a baseline on the same seeded pairs, two knowledge
# modes. The paired table of results.md and the vs_baseline of results.json must agree with
# a recount from the per-run episode files, and each chart and mode gets its picture.
set -u
bin="$1"
share="$(cd "$(dirname "$0")/../.." && pwd)"
. "$(dirname "$0")/lib.sh"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

cat > "$tmp/suite.yaml" <<YAML
episodes: 12
seed: 3
scenarios: [$share/config/scenarios/zhoushan_random.yaml]
knowledge: [{mode: known}, {mode: unknown}]
planners:
  astar: $share/config/planners/astar.yaml
  dstar_lite: $share/config/planners/dstar_lite.yaml
  greedy: $share/config/planners/greedy.yaml
picture: greedy
baseline: dstar_lite
YAML
out="$("$bin/usv" suite --config "$tmp/suite.yaml" --out "$tmp/out" 2>&1)"
check "usv suite runs" "[ $? -eq 0 ]"
md="$tmp/out/results.md"
check "a paired table per mode" "[ \"\$(grep -c '^Paired against dstar_lite' "$md")\" = 2 ]"
# Known chart: A* and D* Lite both sail the optimum on every pair.
check "A* ties D* Lite pair for pair on the known chart" \
  "grep -qF '| astar | 12 | 12 | 0 | 0 | 1.000 | +0.000 ± 0.000 |' '$md'"
check "the baseline is not compared with itself" "! grep -qE '^\\| dstar_lite \\| 12 \\| [0-9]+ \\|' '$md'"
recount="$(python3 - "$tmp/out" <<'PY'
import json, math, sys
out = sys.argv[1]
rows = json.load(open(f"{out}/results.json"))
bad = 0
for r in rows:
    if r["planner"] == "dstar_lite":
        bad += "vs_baseline" in r
        continue
    mine = json.load(open(f"{out}/runs/{r['chart']}_{r['knowledge']}_{r['planner']}.json"))["episodes"]
    base = json.load(open(f"{out}/runs/{r['chart']}_{r['knowledge']}_dstar_lite.json"))["episodes"]
    assert [e["start"] for e in mine] == [e["start"] for e in base], "not the same pairs"
    only_mine = sum(a["outcome"] == "goal" and b["outcome"] != "goal" for a, b in zip(mine, base))
    only_base = sum(b["outcome"] == "goal" and a["outcome"] != "goal" for a, b in zip(mine, base))
    v = r["vs_baseline"]
    n, k = only_mine + only_base, min(only_mine, only_base)
    p = 1.0 if n == 0 else min(1.0, 2 * sum(math.comb(n, i) for i in range(k + 1)) / 2 ** n)
    if (v["pairs"], v["only_this_reached"], v["only_baseline_reached"]) != (len(mine), only_mine, only_base) \
            or abs(v["mcnemar_p"] - p) > 1e-9:
        print("mismatch", r["knowledge"], r["planner"], v, only_mine, only_base, p); bad += 1
    if r["knowledge"] == "unknown" and r["planner"] == "astar":
        bad += only_base == 0  # A* on a blank chart runs aground where D* Lite does not
print(bad)
PY
)"
check "vs_baseline agrees with a recount of the episode files ($recount)" "[ '$recount' = 0 ]"
check "a picture per chart and mode" "[ -s '$tmp/out/zhoushan_known.png' ] && [ -s '$tmp/out/zhoushan_unknown.png' ]"
check "no warning when every pair is within the step limit" "! grep -q WARN <<<\"\$out\""

# Pairs at least 3 km apart on 102 m cells, and 10 moves: none can be reached, and the suite says so.
sed 's/^step_limit: 400/step_limit: 10/' "$share/config/scenarios/zhoushan_random.yaml" |
  sed "s|^chart: ../charts/|chart: $share/config/charts/|" > "$tmp/short.yaml"
sed "s|^scenarios: .*|scenarios: [$tmp/short.yaml]|; s/^episodes: 12/episodes: 3/" "$tmp/suite.yaml" > "$tmp/short_suite.yaml"
short="$("$bin/usv" suite --config "$tmp/short_suite.yaml" --out "$tmp/short_out" 2>&1)"
check "a suite of pairs beyond the step limit runs" "[ $? -eq 0 ]"
check "and warns once, naming the chart and the scenario" \
  "[ \"\$(grep -c WARN <<<\"\$short\")\" = 1 ] && grep -qF '[WARN] zhoushan: 3 of 3 pairs have their goal farther along the water than 10 moves can go (step_limit of $tmp/short.yaml)' <<<\"\$short\""
one="$("$bin/usv" eval --planner astar --scenario "$tmp/short.yaml" --episodes 2 --quiet 2>&1)"
check "usv eval warns the same" \
  "grep -qF '[WARN] 2 of 2 episodes had their goal farther along the water than 10 moves can go (step_limit of $tmp/short.yaml)' <<<\"\$one\""
[ "$fails" -eq 0 ] || { echo "$out"; echo "$short"; echo "$one"; cat "$md"; exit 1; }
