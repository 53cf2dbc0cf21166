# Sourced by the tuning tools (tune_unseen_land_cost.sh, tune_revisit_limit.sh), which choose
# planner settings on the TRAINING charts so that the held-out suites stay unseen by the choice.
#
#   training_chart_suite_head ROOT OUT_DIR EPISODES [MODES]
#
# Writes one scenario per chart of config/scenarios/generalist_train_wide.yaml (the 16 charts
# the generalists' second stages train on) into OUT_DIR/scenarios/: the held-out turku
# scenario's rules (2-8 km pairs, step limit 400, 500 m radar) with its chart swapped, so the
# rules are exactly the zero-shot suite's. Prints the head of a suite over them, up to its
# `planners:`: EPISODES pairs per chart, suite seed 5 (the zero-shot tables use 1 and 2), and
# the zero-shot suite's knowledge blocks, those MODES names (default "known partial unknown";
# "known partial" leaves out unknown mode).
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
  local block
  block=$(sed -n '/^knowledge:/,/^planners:/p' "$root/config/suites/zero_shot.yaml" | sed '/^planners:/d')
  case " $modes " in *" known "*) ;; *) block=$(sed '/mode: known}/d' <<< "$block") ;; esac
  case " $modes " in *" partial "*) ;; *) block=$(sed '/mode: partial/,/}/d' <<< "$block") ;; esac
  case " $modes " in *" unknown "*) ;; *) block=$(sed '/mode: unknown/d' <<< "$block") ;; esac
  echo "$block"
}

# The same head over the validation coasts instead (config/suites/validation.yaml: six real
# coasts no training config touches and no reported table is made on; their scenarios, suite
# seed 5, all three knowledge blocks), EPISODES pairs per chart:
#
#   validation_suite_head ROOT EPISODES
validation_suite_head() {
  local root="$1" episodes="$2" suite="$1/config/suites/validation.yaml" scenarios
  scenarios=$(sed -n 's|^  - \.\./scenarios/\(validation/.*\.yaml\)$|\1|p' "$suite")
  [ -n "$scenarios" ] || { echo "validation_suite_head: no scenarios in $suite" >&2; return 1; }
  echo "episodes: $episodes"
  echo "seed: 5"
  echo "scenarios:"
  for s in $scenarios; do echo "  - $root/config/scenarios/$s"; done
  sed -n '/^knowledge:/,/^planners:/p' "$suite" | sed '/^planners:/d'
}
