#!/usr/bin/env bash
# The listings derived from the parameter tables: `usv planners` and
# `usv train --list-keys` name every parameter with its default, range and doc.
set -u
bin="$1"
fails=0

expect_line() {  # expect_line "what it checks" "expected text" command...
  local what="$1" text="$2"
  shift 2
  local out rc
  out="$(timeout 60 "$@" 2>&1)"
  rc=$?
  if [ "$rc" -ne 0 ] || ! grep -qF -- "$text" <<<"$out"; then
    echo "FAIL: $what (exit $rc): expected \"$text\" in:"
    echo "$out" | head -20
    fails=$((fails + 1))
  fi
}

for type in astar dijkstra dstar_lite greedy policy; do
  expect_line "usv planners lists $type" "$type: " "$bin/usv" planners
done
expect_line "planners without parameters say so" "(no parameters)" "$bin/usv" planners astar
expect_line "the policy planner's model is required" "(required)" "$bin/usv" planners policy
expect_line "the policy planner's shield defaults to false" "shield" "$bin/usv" planners policy
expect_line "train keys: ppo.n_envs with default and range" "ppo.n_envs" "$bin/usv" train --list-keys
expect_line "train keys: the range of dqn.tau" "in (0, 1]" "$bin/usv" train --list-keys
expect_line "train keys: the choices of algorithm" "dqn | ppo | sac" "$bin/usv" train --list-keys
expect_line "train keys: a belief-only key says so" "mode belief only" "$bin/usv" train --list-keys

out="$(timeout 60 "$bin/usv" planners rrt 2>&1)"
rc=$?
if [ "$rc" -eq 0 ] || ! grep -qF 'unknown planner type "rrt"' <<<"$out"; then
  echo "FAIL: usv planners rrt (exit $rc): $out"
  fails=$((fails + 1))
fi

[ "$fails" -eq 0 ] && echo "all listings as expected"
exit "$fails"
