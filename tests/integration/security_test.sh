#!/usr/bin/env bash
# DDS Security with real processes and a keystore made by `usv security` in a temp dir:
#  1. a secured graph (Enforce, an enclave per node) runs the same episodes as an unsecured
#     one of the same seed;
#  2. an unauthenticated participant on the domain discovers none of the secured graph's
#     endpoints and its /usv/cmd writer matches no reader (an unsecured simulator's it sees
#     and matches: the check can fail);
#  3. a participant with the chart node's valid credentials cannot create a /usv/cmd writer;
#  4. `usv bag record -a` with the recorder's enclave records the secured graph, and
#     `usv bag play` with the player's replays it into another secured recorder.
#   security_test.sh BIN [EPISODES]
set -u
bin="$1"
episodes="${2:-6}"
seed=5
share="$(cd "$(dirname "$0")/../.." && pwd)"
tmp="$(mktemp -d)"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null; done
  wait 2>/dev/null
  [ -n "${KEEP_TMP:-}" ] && echo "kept $tmp" || rm -rf "$tmp"
}
trap cleanup EXIT
. "$(dirname "$0")/lib.sh"
take_test_domain   # sets $domain, held until this script exits

value() { sed -n "s/^$1=//p" "$2"; }

ks="$tmp/keystore"
"$bin/usv" security create-keystore "$ks" > /dev/null || { echo "FAIL: create-keystore"; exit 1; }
"$bin/usv" security create-enclave "$ks" /usv/chart_node /usv/radar_sim_node /usv/planner_node \
  /usv/logger_node /usv/recorder /usv/player > /dev/null || { echo "FAIL: create-enclave"; exit 1; }
secure=(env ROS_SECURITY_ENABLE=true ROS_SECURITY_KEYSTORE="$ks" ROS_SECURITY_STRATEGY=Enforce)

# The graph with two readers on every lockstep topic when the recorder runs beside it.
run_graph() {  # OUT READERS [env...]
  local out="$1" readers="$2"
  shift 2
  # A graph whose discovery never completes fails here, with its log, not at ctest's timeout.
  timeout -k 10 -s INT 60 "$@" "$bin/usv" launch "$share/config/launch/demo.yaml" --domain "$domain" --out "$out" \
    planner:="$share/config/planners/astar.yaml" episodes:="$episodes" seed:="$seed" readers:="$readers" \
    > "$out.log" 2>&1
  local rc=$?
  # Killed (137): a node hung in its participant's deletion (seen once) is still there.
  [ "$rc" -ne 137 ] || kill_domain_leftovers
  return "$rc"
}

# Unsecured, a probe that only looks, until it has seen the simulator's endpoints and matched
# its /usv/cmd reader (at most 60 s). Against a lone unsecured simulator, which waits for a chart
# that never comes, so its reader lives until the probe has matched it: beside the whole graph,
# whose six episodes take about a second, the probe on a busy machine matched after the graph
# had gone (2 of 3 runs beside other tests, Dec 22), a race that said nothing about security.
"$bin/usv_radar_sim_node" --scenario "$share/config/scenarios/zhoushan_random.yaml" --domain "$domain" \
  > "$tmp/plain_simulator.log" 2>&1 &
plain_simulator=$!
pids+=("$plain_simulator")
"$bin/security_probe" "$domain" 60 until-matched > "$tmp/probe_plain.txt" 2>&1
kill -INT "$plain_simulator" 2>/dev/null
wait "$plain_simulator"
check "an unsecured simulator's endpoints are discovered by the probe ($(value endpoints "$tmp/probe_plain.txt")) and its /usv/cmd reader matched ($(value cmd_matched "$tmp/probe_plain.txt"))" \
  '[ "$(value endpoints "$tmp/probe_plain.txt")" -gt 0 ] && [ "$(value cmd_matched "$tmp/probe_plain.txt")" -ge 1 ]'
run_graph "$tmp/plain" 1 env
plain_rc=$?
check "unsecured graph exits 0 (got $plain_rc)" '[ "$plain_rc" -eq 0 ]'

# Secured: the recorder (its own enclave), an unauthenticated probe that writes commands, and
# the chart node's credentials trying to write /usv/cmd, all running while the graph runs.
secured_attempt() {
  "${secure[@]}" "$bin/usv" bag record -a -o "$tmp/bag" --domain "$domain" > "$tmp/record.log" 2>&1 &
  recorder=$!
  pids+=("$recorder")
  # The outsider writes until the graph has ended (SIGINT); the insider looks until it has
  # authenticated and seen the graph's endpoints (its writer is refused), or the graph has ended.
  "$bin/security_probe" "$domain" 120 write > "$tmp/probe_outsider.txt" 2>&1 &
  outsider=$!
  "${secure[@]}" ROS_SECURITY_ENCLAVE_OVERRIDE=/usv/chart_node "$bin/security_probe" "$domain" 120 until-matched \
    > "$tmp/probe_chart.txt" 2>&1 &
  insider=$!
  sleep 0.5
  start=$EPOCHREALTIME
  run_graph "$tmp/secure" 2 "${secure[@]}"
  secure_rc=$?
  echo "secured graph: $episodes episodes in $(awk -v a="$start" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.1f", b - a }') s (exit $secure_rc)"
  kill -INT "$outsider" "$insider" 2>/dev/null
  wait "$outsider" "$insider"
  sleep 1
  kill -INT "$recorder"
  wait "$recorder"
  record_rc=$?
  pids=()
}
# A stall's cause, where a CI excerpt around it shows it: the nodes' reports of the match they
# were still waiting for, and what the probes had authenticated.
stall_report() {
  grep -E "still waiting|stopped (before|while)|ERROR|exited" "$tmp/secure.log" | tail -n 12
  for f in "$tmp/probe_outsider.txt" "$tmp/probe_chart.txt"; do
    echo "$(basename "$f"): $(grep -E '^(participants|authenticated|endpoints|cmd_matched)=' "$f" | tr '\n' ' ')"
  done
  tail -n 3 "$tmp/record.log"
}
# A pair of participants that never authenticated, by what it breaks: a node still waiting for a
# match after 10 s, or a recording without the chart whose recorder names the chart node as not
# authenticated (its summary's last line). A pair merely slow to authenticate, which the summary
# also names when the graph ended first (a quarter of the runs here: most often the logger, whose
# topics the recorder does not need), breaks nothing and is not retried.
unauthenticated_pair() {
  grep -qE "still waiting (for .* )?after" "$tmp/secure.log" && return 0
  "$bin/usv" bag info "$tmp/bag" > "$tmp/info_first.txt" 2>&1
  ! grep -qE "^ *Topic: /usv/chart \|.*\| Count: 1 \|" "$tmp/info_first.txt" &&
    grep -qE "not authenticated: (.*, )?chart \(" "$tmp/record.log"
}
secured_attempt
# About 1 secured run in 50 under load has a pair of participants that never authenticated, a
# Fast DDS 2.9 race the match lock does not cover (README, "Why the secured graph stalled"): the
# graph stalls, its waiting node naming the match it lacks, or the recorder misses the chart, its
# summary naming the chart node. Such a run, and only that, gets more tries, each after its
# reports; every check below is made on the last try, which must pass. Two more: in one CI run
# (Dec 25, beside the parallel unit tests) two tries in a row each had one node that authenticated
# none of its 6 peers (the planner, then the logger), and the test passed alone at once after it.
for retry in 1 2; do
  unauthenticated_pair || break
  echo "a pair of the secured run never authenticated; its reports, then try $((retry + 1)) of 3:"
  stall_report
  mv "$tmp/secure.log" "$tmp/secure_try$retry.log"
  mv "$tmp/record.log" "$tmp/record_try$retry.log"
  rm -rf "$tmp/secure" "$tmp/bag"
  secured_attempt
done

check "secured graph exits 0 (got $secure_rc)" '[ "$secure_rc" -eq 0 ]'
[ "$secure_rc" -eq 0 ] || stall_report
check "the secured nodes ran secured (no 'running unsecured' warning)" '! grep -q "running unsecured" "$tmp/secure.log"'
compare=$(python3 - "$tmp/plain/episodes.json" "$tmp/secure/episodes.json" "$episodes" <<'EOF'
import json, sys
try:
    plain = {e["index"]: e for e in json.load(open(sys.argv[1]))["episodes"]}
    secure = {e["index"]: e for e in json.load(open(sys.argv[2]))["episodes"]}
except Exception as e:
    print(f"cannot read the episodes: {e}"); sys.exit(0)
n = int(sys.argv[3])
keys = ["start", "goal", "outcome", "steps", "path", "return", "path_length_m"]
if sorted(plain) != list(range(n)) or sorted(secure) != list(range(n)):
    print(f"episodes: unsecured {sorted(plain)}, secured {sorted(secure)}, want 0..{n-1}"); sys.exit(0)
diff = [f"{i}: {k}" for i in range(n) for k in keys if plain[i][k] != secure[i][k]]
print("same" if not diff else "differ " + ", ".join(diff[:10]))
EOF
)
check "secured episodes equal the unsecured ones ($compare)" '[ "$compare" = same ]'

o="$tmp/probe_outsider.txt"
# Participant announcements are not protected (DDS Security): seeing them proves the probe
# ran while the graph did, so the checks after it are not vacuous.
check "the unauthenticated probe wrote commands while the graph ran ($(tr '\n' ' ' < "$o"))" \
  '[ -n "$(value written "$o")" ] && [ "$(value written "$o")" -gt 0 ] && [ "$(value participants "$o")" -gt 0 ]'
check "the unauthenticated probe discovers no endpoint of the secured graph ($(value endpoints "$o"))" '[ "$(value endpoints "$o")" = 0 ]'
check "its /usv/cmd writer matches no reader ($(value cmd_matched "$o"))" '[ "$(value cmd_matched "$o")" = 0 ]'

c="$tmp/probe_chart.txt"
check "the chart node's credentials authenticate: endpoints discovered ($(value endpoints "$c"))" '[ -n "$(value endpoints "$c")" ] && [ "$(value endpoints "$c")" -gt 0 ]'
check "the chart node's credentials cannot create a /usv/cmd writer ($(value cmd_writer "$c"))" '[ "$(value cmd_writer "$c")" = refused ]'

"$bin/usv" bag info "$tmp/bag" > "$tmp/info.txt" 2>&1
count() { sed -n "s#^ *Topic: $1 |.*| Count: \([0-9]*\) |.*#\1#p" "$tmp/info.txt"; }
steps=$(python3 -c "import json,sys; print(sum(e['steps'] for e in json.load(open(sys.argv[1]))['episodes']))" "$tmp/secure/episodes.json" 2>/dev/null)
check "recorder exits 0 (got $record_rc)" '[ "$record_rc" -eq 0 ]'
check "the recording holds every step on /usv/state, /usv/cmd and /usv/episode ($(count /usv/state), $(count /usv/cmd), $(count /usv/episode); $steps steps)" \
  '[ -n "$steps" ] && [ "$(count /usv/state)" = "$steps" ] && [ "$(count /usv/cmd)" = "$steps" ] && [ "$(count /usv/episode)" = "$steps" ]'
check "the recording holds the chart" '[ "$(count /usv/chart)" = 1 ]'
peers_line=$(tail -n 1 "$tmp/record.log")
check "the recorder's summary names the unauthenticated probe among its peers ($peers_line)" \
  '[[ "$peers_line" == "peers "*" authenticated; not authenticated: "*"security_probe ("* ]]'

"${secure[@]}" "$bin/usv" bag record -a -o "$tmp/bag2" --domain "$domain" > "$tmp/record2.log" 2>&1 &
recorder=$!
pids+=("$recorder")
sleep 1
"${secure[@]}" "$bin/usv" bag play "$tmp/bag" --domain "$domain" > "$tmp/play.log" 2>&1
play_rc=$?
sleep 1
kill -INT "$recorder"
wait "$recorder"
pids=()
recorded() { sed -n 's/^recorded \([0-9]*\) messages.*/\1/p' "$1"; }
check "the player (its enclave) replays every recorded message into a secured recorder (play exit $play_rc; $(recorded "$tmp/record.log") recorded, $(recorded "$tmp/record2.log") re-recorded)" \
  '[ "$play_rc" -eq 0 ] && [ -n "$(recorded "$tmp/record.log")" ] && [ "$(recorded "$tmp/record2.log")" = "$(recorded "$tmp/record.log")" ]'
[ "$fails" -eq 0 ] || { echo "--- logs"; tail -20 "$tmp/plain_simulator.log" "$tmp/plain.log" "$tmp/secure.log" "$tmp/record.log" "$tmp"/probe_*.txt "$tmp/info.txt"; }
exit "$fails"
