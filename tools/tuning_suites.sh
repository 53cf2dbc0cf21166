# Sourced by the tuning tools (tune_policy_setting.sh, tune_unseen_land_cost.sh,
# tune_unknown_cost.sh, tune_revisit_limit.sh), which choose planner settings away from the
# held-out suites so that those stay unseen by the choice: on the TRAINING charts (the default,
# where every setting before Dec 25 2026 was chosen) or, with TUNE_ON=validation in the
# environment, on the six VALIDATION coasts (config/charts/validation/README.md: real coasts no
# training config touches and no reported table is made on).
#
#   tuning_suite_head ROOT OUT_DIR EPISODES [MODES]
#
# prints the head of a suite up to its `planners:` on the charts TUNE_ON names, EPISODES pairs per
# chart, suite seed 5 (the zero-shot tables use 1 and 2), the zero-shot suite's rules and knowledge
# blocks, those MODES names (default "known partial unknown"; "known partial" leaves out unknown).

# The knowledge: block of SUITE_FILE with only the MODES named.
knowledge_block() {
  local suite="$1" modes="$2" block
  block=$(sed -n '/^knowledge:/,/^planners:/p' "$suite" | sed '/^planners:/d')
  case " $modes " in *" known "*) ;; *) block=$(sed '/mode: known}/d' <<< "$block") ;; esac
  case " $modes " in *" partial "*) ;; *) block=$(sed '/mode: partial/,/}/d' <<< "$block") ;; esac
  case " $modes " in *" unknown "*) ;; *) block=$(sed '/mode: unknown/d' <<< "$block") ;; esac
  echo "$block"
}

# One scenario per chart of config/scenarios/generalist_train_wide.yaml (the 16 charts the
# generalists' second stages train on) into OUT_DIR/scenarios/: the held-out turku scenario's
# rules (2-8 km pairs, step limit 400, 500 m radar) with its chart swapped.
training_chart_suite_head() {
  local root="$1" out="$2" episodes="$3" modes="${4:-known partial unknown}" charts c name
  charts=$(sed -n 's|^  - \.\./charts/\(.*\)\.yaml$|\1|p' "$root/config/scenarios/generalist_train_wide.yaml")
  [ -n "$charts" ] || { echo "training_chart_suite_head: no charts in generalist_train_wide.yaml" >&2; return 1; }
  mkdir -p "$out/scenarios"
  echo "episodes: $episodes"
  echo "seed: 5"
  echo "scenarios:"
  for c in $charts; do
    name="${c//\//_}"
    sed -e "s|^chart: .*|chart: $root/config/charts/$c.yaml|" -e '/^# /d' \
        "$root/config/scenarios/heldout/turku_random.yaml" > "$out/scenarios/$name.yaml"
    echo "  - $out/scenarios/$name.yaml"
  done
  knowledge_block "$root/config/suites/zero_shot.yaml" "$modes"
}

# The validation coasts' scenarios (config/suites/validation.yaml, the held-out scenarios' rules).
validation_suite_head() {
  local root="$1" episodes="$2" modes="${3:-known partial unknown}" suite="$1/config/suites/validation.yaml" scenarios
  scenarios=$(sed -n 's|^  - \.\./scenarios/\(validation/.*\.yaml\)$|\1|p' "$suite")
  [ -n "$scenarios" ] || { echo "validation_suite_head: no scenarios in $suite" >&2; return 1; }
  echo "episodes: $episodes"
  echo "seed: 5"
  echo "scenarios:"
  for s in $scenarios; do echo "  - $root/config/scenarios/$s"; done
  knowledge_block "$suite" "$modes"
}

tuning_suite_head() {
  local root="$1" out="$2" episodes="$3" modes="${4:-known partial unknown}"
  case "${TUNE_ON:-training}" in
    training) training_chart_suite_head "$root" "$out" "$episodes" "$modes" ;;
    validation) validation_suite_head "$root" "$episodes" "$modes" ;;
    *) echo "${0##*/}: TUNE_ON=${TUNE_ON}: expected training or validation" >&2; return 2 ;;
  esac
}
