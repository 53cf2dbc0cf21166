#!/usr/bin/env bash
# SIGKILL of the simulator under `usv launch`: it is not respawnable (it owns the run),
# so the launcher reports how it ended, stops the other nodes cleanly and exits non-zero.
set -u
bin="$1"
share="$(cd "$(dirname "$0")/../.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/lib.sh"
take_test_domain   # sets $domain, held until this script exits
launch_demo_with_greedy "$tmp/run" "$tmp/out.txt"
wait_for_logged_episode "$tmp/run/episodes.csv" 300
sim=$(grep -E "\[launch\] started simulator \(pid " "$tmp/out.txt" | sed -E 's/.*\(pid ([0-9]+).*/\1/')
kill -9 "$sim"
start=$(date +%s)
wait "$launcher"
rc=$?
took=$(( $(date +%s) - start ))
check "launcher exits non-zero (got $rc)" '[ "$rc" -ne 0 ]'
check "launcher reports the kill" 'grep -q "\[launch\] simulator killed by signal 9" "$tmp/out.txt" &&
  grep -q "\[launch\] node simulator failed: killed by signal 9" "$tmp/out.txt"'
check "the simulator is not respawned" '! grep -q "respawn.* simulator" "$tmp/out.txt"'
check "the other three stop cleanly" '[ "$(grep -c "exited with status 0" "$tmp/out.txt")" -eq 3 ]'
check "graph stops within 10 s (took $took s)" '[ "$took" -le 10 ]'
check "no node process is left" '! pgrep -f "$tmp/run" >/dev/null'
[ "$fails" -eq 0 ] || tail -20 "$tmp/out.txt"
echo "simulator kill: $(( 6 - fails )) passed, $fails failed"
[ "$fails" -eq 0 ]
