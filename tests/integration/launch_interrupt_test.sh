#!/usr/bin/env bash
# Ctrl-C on `usv launch`: every node gets SIGINT, stops cleanly, the logger still
# writes what it has, and the launcher exits 0 within the grace period. Then the launcher
# killed outright (SIGKILL, as a timeout -k does): the kernel interrupts each node
# (PR_SET_PDEATHSIG), so none outlives it and the logger still writes what it has.
set -u
bin="$1"
share="$(cd "$(dirname "$0")/../.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/lib.sh"
take_test_domain   # sets $domain, held until this script exits
launch_demo_with_greedy "$tmp/run" "$tmp/out.txt"
# Interrupt once the logger has written an episode (the simulator's "episode 0:" line can
# come before the logger has the episode), so "kept the finished episodes" has one to keep.
wait_for_logged_episode "$tmp/run/episodes.csv" 200
kill -INT "$launcher"
start=$(date +%s)
wait "$launcher"
rc=$?
took=$(( $(date +%s) - start ))
check "launcher exits 0 after Ctrl-C (got $rc)" '[ "$rc" -eq 0 ]'
check "graph stops within 10 s (took $took s)" '[ "$took" -le 10 ]'
check "every node stopped cleanly" '[ "$(grep -c "exited with status 0" "$tmp/out.txt")" -eq 4 ]'
check "logger kept the finished episodes" 'grep -q "\"outcome\"" "$tmp/run/episodes.json"'
# By the nodes' environment (usv launch passes ROS_DOMAIN_ID): "--domain $domain" in a command line
# would also match another test's --domain 1$domain.
check "no node process is left" '[ -z "$(domain_processes)" ] && ! pgrep -f "$tmp/run" >/dev/null'
[ "$fails" -eq 0 ] || { cat "$tmp/out.txt" | tail -20; }

launch_demo_with_greedy "$tmp/killed" "$tmp/killed.txt"
wait_for_logged_episode "$tmp/killed/episodes.csv" 200
kill -KILL "$launcher"
wait "$launcher" 2>/dev/null
# Nodes that print nothing meanwhile would not even die of SIGPIPE on the launcher's closed pipe.
left=""
for _ in $(seq 1 50); do   # 5 s at most
  left="$(domain_processes)"
  [ -z "$left" ] && break
  sleep 0.1
done
check "no node outlives a launcher killed with SIGKILL (left: ${left:-none})" '[ -z "$left" ]'
check "the logger of a killed launcher kept the finished episodes" 'grep -q "\"outcome\"" "$tmp/killed/episodes.json"'
[ -z "$left" ] || kill_domain_leftovers
echo "launch interrupt: $(( 7 - fails )) passed, $fails failed"
[ "$fails" -eq 0 ]
