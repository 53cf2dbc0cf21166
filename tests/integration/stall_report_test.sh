#!/usr/bin/env bash
# A graph that cannot start names what is missing: a node waiting for a peer says every 10 s
# which match it still lacks, and again when it is stopped (what a user, or a test's log,
# needs when a graph stalls). Three incomplete graphs, each in its own namespace of one domain:
#   /a: chart, planner and a simulator that wants a logger and two readers per topic;
#   /b: a simulator and a planner with no chart node;
#   /c: chart, simulator and a planner that wants two /usv/cmd readers (a recorder's) first;
#   /d: a logger with no simulator;
#   /e: a secured chart node and simulator, and an unsecured planner they cannot authenticate.
# Every report ends with the peers the node heard and, secured, which it did not authenticate.
#   stall_report_test.sh BIN
set -u
bin="$1"
share="$(cd "$(dirname "$0")/../.." && pwd)"
scenario="$share/config/scenarios/zhoushan_random.yaml"
tmp="$(mktemp -d)"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null; done
  wait 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
. "$(dirname "$0")/lib.sh"
take_test_domain   # sets $domain, held until this script exits

start() {  # LOG COMMAND...
  local log="$1"
  shift
  "$@" --domain "$domain" > "$log" 2>&1 &
  pids+=($!)
}
start "$tmp/a_chart.log" "$bin/usv_chart_node" --scenario "$scenario" --namespace /a
start "$tmp/a_planner.log" "$bin/usv_planner_node" --scenario "$scenario" --planner astar --namespace /a
start "$tmp/a_sim.log" "$bin/usv_radar_sim_node" --scenario "$scenario" --namespace /a \
  --wait-for-logger --wait-for-readers 2
start "$tmp/b_sim.log" "$bin/usv_radar_sim_node" --scenario "$scenario" --namespace /b
start "$tmp/b_planner.log" "$bin/usv_planner_node" --scenario "$scenario" --planner astar --namespace /b
start "$tmp/c_chart.log" "$bin/usv_chart_node" --scenario "$scenario" --namespace /c
start "$tmp/c_planner.log" "$bin/usv_planner_node" --scenario "$scenario" --planner astar --namespace /c \
  --wait-for-readers 2
start "$tmp/c_sim.log" "$bin/usv_radar_sim_node" --scenario "$scenario" --namespace /c --step-timeout-ms 60000
start "$tmp/d_logger.log" "$bin/usv_logger_node" --out "$tmp/d_out" --namespace /d
ks="$tmp/keystore"
"$bin/usv" security create-keystore "$ks" > /dev/null && "$bin/usv" security create-enclave "$ks" \
  /usv/chart_node /usv/radar_sim_node > /dev/null || { echo "FAIL: the keystore"; exit 1; }
secure=(env ROS_SECURITY_ENABLE=true ROS_SECURITY_KEYSTORE="$ks" ROS_SECURITY_STRATEGY=Enforce)
start "$tmp/e_chart.log" "${secure[@]}" "$bin/usv_chart_node" --scenario "$scenario" --namespace /e
start "$tmp/e_sim.log" "${secure[@]}" "$bin/usv_radar_sim_node" --scenario "$scenario" --namespace /e
start "$tmp/e_planner.log" "$bin/usv_planner_node" --scenario "$scenario" --planner astar --namespace /e
# Past 10 s from the latest wait's start (a secured simulator waits for its planner only once its
# chart has come, after the handshakes), before the 20 s reports.
sleep 15
for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null; done
wait
pids=()

a="planners on /a/cmd 1 of 1; readers on /a/state 1 of 2, /a/radar 1 of 2, /a/episode 0 of 2"
check "a simulator missing its logger and a reader per topic says which, after 10 s ($a)" \
  'grep -qF "still waiting after 10 s: $a" "$tmp/a_sim.log"'
# Every node is stopped at once: the /a planner may have left first, taking its matches.
check "... and again when stopped" \
  'grep -qE "stopped before the first step: planners on /a/cmd [01] of 1; readers on /a/state [01] of 2, /a/radar [01] of 2, /a/episode 0 of 2; peers " "$tmp/a_sim.log"'
check "a simulator with no chart node says no chart writer matched, after 10 s" \
  'grep -qF "still waiting for the chart after 10 s: 0 chart writers matched on /b/chart" "$tmp/b_sim.log"'
check "... and again when stopped" \
  'grep -qF "stopped while waiting for the chart: 0 chart writers matched on /b/chart" "$tmp/b_sim.log"'
check "a planner with no chart node says so, after 10 s" \
  'grep -qF "still waiting for the chart after 10 s: 0 chart writers matched on /b/chart; peers " "$tmp/b_planner.log"'
check "a planner short of /usv/cmd readers says how many matched, after 10 s" \
  'grep -qF "still waiting after 10 s for 2 readers on /c/cmd: 1 matched" "$tmp/c_planner.log"'
check "a logger that no simulator reaches says so, after 10 s" \
  'grep -qF "still waiting for episode events after 10 s: /d/episode 0 simulators matched; peers " "$tmp/d_logger.log"'
check "an unsecured node's report counts the peers it heard" \
  'grep -qE "still waiting after 10 s: .*; peers [1-9][0-9]* announced$" "$tmp/a_sim.log"'
e_report=$(grep -m1 "still waiting after 10 s" "$tmp/e_sim.log")
check "a secured simulator names the planner it could not authenticate, not its chart node ($e_report)" \
  '[[ "$e_report" == *"authenticated; not authenticated: "*"e.planner ("* ]] && [[ "$e_report" != *"e.chart ("* ]]'
check "a complete part of a graph reports no wait (the /a planner)" '! grep -q "still waiting" "$tmp/a_planner.log"'
[ "$fails" -eq 0 ] || tail -n 5 "$tmp"/*.log
exit "$fails"
