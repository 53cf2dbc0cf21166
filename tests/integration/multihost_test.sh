#!/usr/bin/env bash
# Several hosts, emulated: the chart node and the logger in one network namespace, the
# simulator in a second, the planner in a third, over UDP only (FASTDDS_BUILTIN_TRANSPORTS=
# UDPv4: no shared memory between them even though /dev/shm is shared). Every run's episodes
# must equal the same seed's `usv eval` (which tests/integration/graph_test.cpp pins to the
# one-host graph), each logged once.
#   multihost_test.sh BIN MODE [EPISODES] [SEED]
# MODE:
#   multicast  veth pairs on a Linux bridge; discovery by multicast (Fast DDS's default)
#   peers      netem_relay with multicast dropped; discovery by ROS_STATIC_PEERS and
#              ROS_AUTOMATIC_DISCOVERY_RANGE=OFF
#   server     netem_relay with multicast dropped; first, without a server, the simulator
#              must find no planner (so multicast is really off), then the graph runs through
#              a Fast DDS Discovery Server (fast-discovery-server, what `fastdds discovery -i 0`
#              runs; ROS_DISCOVERY_SERVER)
#   netem      netem_relay with multicast, twice: plain, then with 5 % loss, 20 ms delay and
#              25 % reordering on every packet between namespaces; prints steps/s of both runs
#              and their ratio
# Needs root (ip netns, /dev/net/tun). Without it: exit 77 (ctest: skipped) with the reason,
# or 1 when USV_NETNS_REQUIRED=1 (tools/test.sh sets it when it runs as root).
set -u
bin="$1"
mode="$2"
episodes="${3:-5}"
seed="${4:-3}"
share="$(cd "$(dirname "$0")/../.." && pwd)"
. "$(dirname "$0")/lib.sh"   # check
scenario="$share/config/scenarios/zhoushan_random.yaml"
planner="$share/config/planners/astar.yaml"

unprivileged() {
  echo "multihost ($mode): $1; these tests need root and ip netns (sudo ctest -L netns)" >&2
  [ "${USV_NETNS_REQUIRED:-0}" = 1 ] && exit 1
  exit 77
}
[ "$(id -u)" -eq 0 ] || unprivileged "not root"
command -v ip > /dev/null || unprivileged "no ip command (Debian package iproute2)"
[ -c /dev/net/tun ] || unprivileged "no /dev/net/tun"
if [ "$mode" = server ] && ! command -v fast-discovery-server > /dev/null; then
  unprivileged "no fast-discovery-server command (Debian package fastdds-tools)"
fi

tag="usv$$"
spaces=("${tag}a" "${tag}b" "${tag}c")
addr=(10.77.0.1 10.77.0.2 10.77.0.3)
tmp="$(mktemp -d)"
pids=()
relay=""
cleanup() {
  for p in "${pids[@]}" $relay; do kill -INT "$p" 2> /dev/null; done
  for p in "${pids[@]}" $relay; do wait "$p" 2> /dev/null; done
  for ns in "${spaces[@]}" "${tag}s"; do ip netns del "$ns" 2> /dev/null; done
  [ -n "${KEEP_TMP:-}" ] && echo "kept $tmp" || rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 1' INT TERM
for ns in "${spaces[@]}"; do
  ip netns add "$ns" || unprivileged "ip netns add failed"
  ip -n "$ns" link set lo up
done

# Each namespace gets usv0 with its address; multicast routes there as on a LAN.
address_links() {
  for i in 0 1 2; do
    ip -n "${spaces[$i]}" addr add "${addr[$i]}/24" dev usv0
    ip -n "${spaces[$i]}" link set usv0 up
    ip -n "${spaces[$i]}" route add 224.0.0.0/4 dev usv0
  done
}
bridge_links() {
  ip netns add "${tag}s"
  ip -n "${tag}s" link add br0 type bridge mcast_snooping 0
  ip -n "${tag}s" link set br0 up
  for i in 0 1 2; do
    ip link add "v$i" netns "${tag}s" type veth peer name usv0 netns "${spaces[$i]}"
    ip -n "${tag}s" link set "v$i" master br0 up
  done
  address_links
}
# netem_relay ARGS...: the user-space switch, with TUN devices usv0 in the three namespaces.
relay_links() {
  local args=(--dev usv0 --seed "$seed")
  for i in 0 1 2; do args+=(--netns "${spaces[$i]}:${addr[$i]}"); done
  "$bin/netem_relay" "${args[@]}" "$@" > "$tmp/relay.out" 2> "$tmp/relay.err" &
  relay=$!
  for _ in $(seq 100); do grep -q ready "$tmp/relay.out" && break; sleep 0.05; done
  grep -q ready "$tmp/relay.out" || { echo "FAIL: netem_relay did not start: $(cat "$tmp/relay.err")"; exit 1; }
  address_links
}
stop_relay() {
  kill -INT "$relay" && wait "$relay"
  relay=""
  cat "$tmp/relay.err"
}

"$bin/usv" eval --planner astar --quiet --episodes "$episodes" --seed "$seed" \
  --json "$tmp/reference.json" > /dev/null 2>&1 || { echo "FAIL: usv eval"; exit 1; }

# node_in NS_INDEX OUT CMD...: a node in a namespace, in the background, UDP only, for 120 s
# at most.
node_in() {
  local i="$1" out="$2"
  shift 2
  # timeout: a run that hangs ends (SIGINT, then the checks fail) instead of the test.
  timeout -s INT 120 ip netns exec "${spaces[$i]}" env FASTDDS_BUILTIN_TRANSPORTS=UDPv4 "$@" > "$out" 2>&1 &
  pids+=($!)
}
# run_graph NAME [VAR=VALUE...]: chart and logger in a, simulator in b, planner in c; waits
# for the simulator and the logger; the simulator's loop_stats line goes to NAME/stats.
run_graph() {
  local name="$1" d="$tmp/$1" started=${#pids[@]}
  shift
  mkdir -p "$d"
  node_in 0 "$d/chart.txt" env "$@" "$bin/usv_chart_node" --scenario "$scenario"
  node_in 0 "$d/logger.txt" env "$@" "$bin/usv_logger_node" --out "$d/run" --scenario "$scenario" --exit-after-last-episode
  node_in 2 "$d/planner.txt" env "$@" "$bin/usv_planner_node" --planner-config "$planner" --scenario "$scenario"
  node_in 1 "$d/simulator.txt" env "$@" "$bin/usv_radar_sim_node" --scenario "$scenario" --episodes "$episodes" \
    --seed "$seed" --wait-for-logger --step-timeout-ms 30000 --stats
  local sim=${pids[-1]} logger=${pids[$((started + 1))]} rc=0
  wait "$sim" || rc=$?
  wait "$logger" || rc=$?
  for p in "${pids[@]:$started}"; do kill -INT "$p" 2> /dev/null; done
  for p in "${pids[@]:$started}"; do wait "$p" 2> /dev/null; done
  pids=("${pids[@]:0:$started}")
  grep -h "loop_stats" "$d/simulator.txt" > "$d/stats"
  return $rc
}

# same_as_reference NAME: every episode logged once, equal to usv eval's.
same_as_reference() {
  python3 - "$tmp/reference.json" "$tmp/$1/run/episodes.json" "$episodes" << 'EOF'
import json, sys
ref = json.load(open(sys.argv[1]))["episodes"]
try:
    run = json.load(open(sys.argv[2]))["episodes"]
except (OSError, ValueError) as e:
    print(f"  no episodes.json: {e}")
    sys.exit(1)
n = int(sys.argv[3])
ids = sorted(e["index"] for e in run)
problems = [] if ids == list(range(n)) else [f"episodes {ids}, want 0..{n - 1} once each"]
keys = ["start", "goal", "outcome", "steps", "path", "return", "path_length_m"]
by_index = {e["index"]: e for e in run}
for r in ref:
    e = by_index.get(r["index"])
    diff = [k for k in keys if e is not None and e[k] != r[k]]
    if diff:
        problems.append(f"episode {r['index']}: {', '.join(diff)} differ")
print(f"  {len(run)} episodes logged, {sum(r['steps'] for r in ref)} steps; outcomes "
      + " ".join(e["outcome"] for e in sorted(run, key=lambda e: e["index"])))
for p in problems[:10]:
    print("  " + p)
sys.exit(1 if problems else 0)
EOF
}
steps_per_s() { sed -E 's/.*steps_per_s=([0-9.]+).*/\1/' "$tmp/$1/stats"; }
show_logs() { for f in "$tmp/$1"/*.txt; do echo "--- $f"; tail -5 "$f"; done; }

case "$mode" in
  multicast)
    bridge_links
    run_graph bridge; rc=$?
    check "graph over a bridge, multicast discovery, exits 0 (got $rc)" '[ "$rc" -eq 0 ]'
    check "episodes equal the one-host run" 'same_as_reference bridge'
    echo "steps/s: $(steps_per_s bridge)"
    [ "$fails" -eq 0 ] || show_logs bridge
    ;;
  peers)
    relay_links --no-multicast
    run_graph peers ROS_STATIC_PEERS="${addr[0]};${addr[1]};${addr[2]}" ROS_AUTOMATIC_DISCOVERY_RANGE=OFF; rc=$?
    check "graph with static peers and no multicast exits 0 (got $rc)" '[ "$rc" -eq 0 ]'
    check "episodes equal the one-host run" 'same_as_reference peers'
    stop_relay
    [ "$fails" -eq 0 ] || show_logs peers
    ;;
  server)
    relay_links --no-multicast
    # Without a server or peers nothing crosses: the simulator waits, alone.
    mkdir -p "$tmp/alone"
    node_in 2 "$tmp/alone/planner.txt" "$bin/usv_planner_node" --planner-config "$planner" --scenario "$scenario"
    node_in 1 "$tmp/alone/simulator.txt" "$bin/usv_radar_sim_node" --scenario "$scenario" --episodes 1 --seed "$seed"
    sleep 6
    check "without a server the simulator finds no planner in 6 s" \
      '! grep -q "episode 0:" "$tmp/alone/simulator.txt" && kill -0 ${pids[-1]} 2> /dev/null'
    for p in "${pids[@]}"; do kill -INT "$p" 2> /dev/null; wait "$p" 2> /dev/null; done
    pids=()
    # What `fastdds discovery -i 0 -l ADDR -p 11811` runs; that Python wrapper does not pass
    # SIGINT on to the server, so the test starts the server itself.
    ip netns exec "${spaces[0]}" fast-discovery-server -i 0 -l "${addr[0]}" -p 11811 > "$tmp/server.txt" 2>&1 &
    pids+=($!)
    run_graph server ROS_DISCOVERY_SERVER="${addr[0]}:11811"; rc=$?
    check "graph through the discovery server exits 0 (got $rc)" '[ "$rc" -eq 0 ]'
    check "episodes equal the one-host run" 'same_as_reference server'
    stop_relay
    [ "$fails" -eq 0 ] || { show_logs server; tail -5 "$tmp/server.txt"; }
    ;;
  netem)
    relay_links
    run_graph plain; rc=$?
    check "graph over the plain relay exits 0 (got $rc)" '[ "$rc" -eq 0 ]'
    check "episodes equal the one-host run" 'same_as_reference plain'
    stop_relay
    relay_links --loss 0.05 --delay-ms 20 --reorder 0.25
    run_graph impaired; rc=$?
    check "graph with 5 % loss, 20 ms delay, 25 % reordering exits 0 (got $rc)" '[ "$rc" -eq 0 ]'
    check "episodes equal the one-host run, nothing lost" 'same_as_reference impaired'
    stop_relay
    plain=$(steps_per_s plain)
    impaired=$(steps_per_s impaired)
    echo "plain relay: $(cat "$tmp/plain/stats")"
    echo "impaired:    $(cat "$tmp/impaired/stats")"
    awk -v a="$plain" -v b="$impaired" 'BEGIN { printf "steps/s plain %.1f, impaired %.1f, ratio impaired/plain %.3f\n", a, b, b / a }'
    [ "$fails" -eq 0 ] || { show_logs plain; show_logs impaired; }
    ;;
  *)
    echo "unknown mode $mode (multicast, peers, server, netem)" >&2
    exit 2
    ;;
esac
echo "multihost $mode: $fails failed"
[ "$fails" -eq 0 ]
