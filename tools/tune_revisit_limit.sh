#!/usr/bin/env bash
# Chooses the generalists' `revisit_limit` (common/rl/include/usv/rl/policy_planner.hpp: at a
# cell visited more than K times, the move is the route's) on the TRAINING charts, or with
# TUNE_ON=validation on the six validation coasts, so the held-out suites stay unseen by the
# choice:
#
#   tools/tune_revisit_limit.sh [BUILD_DIR] [OUT_DIR] [EPISODES] [LIMITS] [GUIDED_MODEL PURE_MODEL]
#
# LIMITS (default "0 1 2 3 4 8"; 0 = never) is tried for the shipped guided and pure
# generalists as their shipped configs run them, beside dstar_lite, EPISODES (default 50)
# random pairs on each training chart: tools/tune_policy_setting.sh with KEY revisit_limit,
# which says how, and writes OUT_DIR/tune.md.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
exec "$root/tools/tune_policy_setting.sh" "${1:-$root/build}" "${2:-$root/runs/tune_revisit_limit}" \
  "${3:-50}" revisit_limit "${4:-0 1 2 3 4 8}" "${5:-}" "${6:-}"
