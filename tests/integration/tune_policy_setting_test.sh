#!/usr/bin/env bash
# tools/tune_policy_setting.sh end to end on the validation coasts, where the learned planners'
# settings are chosen: it runs the shipped generalist configs with the setting replaced on the
# six validation scenarios only (no training chart, no held-out one), pairs each value with the
# first, and refuses a TUNE_ON it does not know; the other tuning tools take the same TUNE_ON.
set -u
bin="$1"
root="$(cd "$(dirname "$0")/../.." && pwd)"
. "$(dirname "$0")/lib.sh"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
build="$(dirname "$bin")"   # the script takes the build folder, bin/ below it

out="$(TUNE_ON=validation "$root/tools/tune_policy_setting.sh" "$build" "$tmp/v" 2 route_tie_tolerance "off 0" 2>&1)"
check "a sweep on the validation coasts runs" "[ $? -eq 0 ]"
suite="$tmp/v/suite.yaml"
check "over the six validation scenarios" \
  "[ \"\$(grep -c '^  - $root/config/scenarios/validation/.*_random.yaml$' '$suite')\" = 6 ]"
check "and no other chart" "! grep -q 'heldout\|generalist_train\|/scenarios/[a-z_]*\.yaml$' '$suite'"
check "each value of both generalists beside D* Lite" \
  "grep -q '^  generalist_guided_0: ' '$suite' && grep -q '^  generalist_off: ' '$suite' && grep -q '^  dstar_lite: ' '$suite'"
check "the value 'off' leaves the key out" "! grep -q '^route_tie_tolerance:' '$tmp/v/planners/generalist_off.yaml'"
check "a value replaces the shipped one" "[ \"\$(grep -c '^route_tie_tolerance: 0$' '$tmp/v/planners/generalist_0.yaml')\" = 1 ]"
md="$tmp/v/tune.md"
check "the pooled table has a row per planner" "grep -q '^| generalist_guided_0 | ' '$md' && grep -q '^| dstar_lite | ' '$md'"
check "and each value is paired with the first, model by model" \
  "grep -q '^| generalist_guided_0 | generalist_guided_off | ' '$md' && grep -q '^| generalist_0 | generalist_off | ' '$md'"
check "over 12 pairs a mode (six coasts, 2 pairs each)" \
  "[ \"\$(python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); print(sum(x[\"episodes\"] for x in r if x[\"planner\"]==\"dstar_lite\" and x[\"knowledge\"]==\"unknown\"))' '$tmp/v/suite/results.json')\" = 12 ]"

# The other tuning tools take the same TUNE_ON (tools/tuning_suites.sh).
unknown="$(TUNE_ON=validation "$root/tools/tune_unknown_cost.sh" "$build" "$tmp/u" 2 "1 2" 2>&1)"
check "tune_unknown_cost.sh sweeps on the validation coasts too" \
  "[ $? -eq 0 ] && [ \"\$(grep -c '^  - $root/config/scenarios/validation/' '$tmp/u/suite.yaml')\" = 6 ] && grep -q '^| pure_2 | ' '$tmp/u/tune.md'"
check "in unknown mode only" "grep -q 'mode: unknown' '$tmp/u/suite.yaml' && ! grep -q 'mode: known\|mode: partial' '$tmp/u/suite.yaml'"
expect_error "tune_unseen_land_cost.sh refuses an unknown TUNE_ON by name" "TUNE_ON=coast: expected training or validation" \
  env TUNE_ON=coast "$root/tools/tune_unseen_land_cost.sh" "$build" "$tmp/y" 2 "0 32"
expect_error "an unknown TUNE_ON is refused by name" "TUNE_ON=coast: expected training or validation" \
  env TUNE_ON=coast "$root/tools/tune_policy_setting.sh" "$build" "$tmp/x" 2 route_tie_tolerance "0"
expect_error "a sweep without its values is refused" "give the VALUES of route_tie_tolerance" \
  "$root/tools/tune_policy_setting.sh" "$build" "$tmp/x" 2 route_tie_tolerance
[ "$fails" -eq 0 ] || { echo "$out"; echo "$unknown"; cat "$suite" "$md"; exit 1; }
