#!/usr/bin/env bash
# Installs, builds and runs the default test set: unit and integration tests, without
# the ones labelled slow (run those with: ctest --test-dir build -L slow).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/tools/build.sh"
# As root the several-hosts tests (label netns) must run: a missing privilege fails them.
if [ "$(id -u)" -eq 0 ]; then export USV_NETNS_REQUIRED=1; fi
ctest --test-dir "$root/build" -LE slow -j2 --output-on-failure --timeout 600
