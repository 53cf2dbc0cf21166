#!/usr/bin/env bash
# Respawn under `usv launch`: SIGKILL of the planner, the logger and the chart node at
# seeded random moments of a run; the launcher respawns them (config/launch/demo.yaml),
# and every episode is logged exactly once, equal to the same seed's undisturbed run
# (`usv eval`, which tests/integration/graph_test.cpp pins to the graph cell for cell).
#   respawn_test.sh BIN [EPISODES] [SEED] [MIN_GAP_S MAX_GAP_S]
# Prints the kills, the respawn latencies and the episodes compared.
set -u
bin="$1"
episodes="${2:-200}"
seed="${3:-7}"
min_gap="${4:-0.3}"
max_gap="${5:-1.2}"
share="$(cd "$(dirname "$0")/../.." && pwd)"
tmp="$(mktemp -d)"
launcher=""
cleanup() {
  [ -n "$launcher" ] && kill -INT "$launcher" 2>/dev/null && wait "$launcher" 2>/dev/null
  [ -n "${KEEP_TMP:-}" ] && echo "kept $tmp" || rm -rf "$tmp"
}
trap cleanup EXIT
. "$(dirname "$0")/lib.sh"
take_test_domain   # sets $domain, held until this script exits
RANDOM=$seed

"$bin/usv" eval --planner astar --quiet --episodes "$episodes" --seed "$seed" \
  --json "$tmp/reference.json" > /dev/null || { echo "FAIL: usv eval"; exit 1; }

# Every output line with the time it came, to measure how long a respawn takes.
stamp() { while IFS= read -r line; do printf '%s %s\n' "$EPOCHREALTIME" "$line"; done; }
"$bin/usv" launch "$share/config/launch/demo.yaml" --domain "$domain" --out "$tmp/run" --grace-ms 20000 \
  planner:="$share/config/planners/astar.yaml" episodes:="$episodes" seed:="$seed" \
  > >(stamp > "$tmp/out.txt") 2>&1 &
launcher=$!

# The node's live pid, from the launcher's "started"/"respawned NAME (pid N" lines.
pid_of() {
  local pid
  pid=$(grep -E "\[launch\] (started|respawned) $1 \(pid " "$tmp/out.txt" | tail -1 | sed -E 's/.*\(pid ([0-9]+).*/\1/')
  [ -n "$pid" ] && grep -q "usv_" "/proc/$pid/cmdline" 2>/dev/null && echo "$pid"
}
# Whether the node's latest instance is working: its "ready" line follows its last start
# (the planner's: it has the chart).
declare -A ready_line=([planner]='\[planner\].*chart received' [logger]='\[logger\].*logging to'
                      [chart]='\[chart\].*published on /usv/chart')
is_up() {
  local started ready
  started=$(grep -nE "\[launch\] (started|respawned) $1 \(pid " "$tmp/out.txt" | tail -1 | cut -d: -f1)
  ready=$(grep -nE "${ready_line[$1]}" "$tmp/out.txt" | tail -1 | cut -d: -f1)
  [ -n "$started" ] && [ -n "$ready" ] && [ "$ready" -gt "$started" ]
}
episodes_done() { grep -c "\[simulator\].*episode [0-9]*: " "$tmp/out.txt"; }
declare -A kills=([planner]=0 [logger]=0 [chart]=0)
kill_log="$tmp/kills.txt"
: > "$kill_log"
# Kills stop before the last tenth of the run, and at 4 per node: the launcher gives up
# on a node after 5 respawns within 60 s (a crash loop).
last_kill_at=$(( episodes * 9 / 10 ))
nodes=(planner logger chart)
# The first three kills take each node once, in a seeded order, so that a run that ends
# quickly (200 episodes take 9 s on an idle machine) has still killed all three; the rest
# are drawn at random.
first=(planner logger chart)
for i in 2 1; do j=$(( RANDOM % (i + 1) )); t=${first[$i]}; first[$i]=${first[$j]}; first[$j]=$t; done
done_kills=0
while kill -0 "$launcher" 2>/dev/null; do
  gap=$(awk -v a="$min_gap" -v b="$max_gap" -v r=$RANDOM 'BEGIN { printf "%.3f", a + (b - a) * r / 32767 }')
  if [ "$done_kills" -lt 3 ]; then victim=${first[$done_kills]}; else victim=${nodes[$(( RANDOM % 3 ))]}; fi
  sleep "$gap"
  [ "$(episodes_done)" -ge 1 ] || continue
  [ "$(episodes_done)" -lt "$last_kill_at" ] || break
  ! grep -q "stopping the graph" "$tmp/out.txt" || break
  [ "${kills[$victim]}" -lt 4 ] || continue
  # One node down at a time: a kill waits until every node is up again.
  is_up planner && is_up logger && is_up chart || continue
  pid=$(pid_of "$victim") || continue
  kill -9 "$pid" 2>/dev/null || continue
  kills[$victim]=$(( ${kills[$victim]} + 1 ))
  done_kills=$(( done_kills + 1 ))
  echo "$EPOCHREALTIME $victim $pid at episode $(episodes_done)" >> "$kill_log"
done
wait "$launcher"
rc=$?
launcher=""
sleep 0.2  # the stamping loop writes the launcher's last lines

total_kills=$(( ${kills[planner]} + ${kills[logger]} + ${kills[chart]} ))
check "launcher exits 0 (got $rc)" '[ "$rc" -eq 0 ]'
check "planner, logger and chart node were each killed (${kills[planner]}, ${kills[logger]}, ${kills[chart]})" \
  '[ "${kills[planner]}" -ge 1 ] && [ "${kills[logger]}" -ge 1 ] && [ "${kills[chart]}" -ge 1 ]'
check "every kill was respawned ($(grep -c "respawned " "$tmp/out.txt") respawns for $total_kills kills)" \
  '[ "$(grep -c "\[launch\] respawned " "$tmp/out.txt")" -eq "$total_kills" ]'
compare=$(python3 - "$tmp/reference.json" "$tmp/run/episodes.json" "$tmp/run/episodes.csv" "$episodes" <<'EOF'
import csv, json, sys
ref = json.load(open(sys.argv[1]))["episodes"]
run = json.load(open(sys.argv[2]))["episodes"]
rows = list(csv.DictReader(open(sys.argv[3])))
n = int(sys.argv[4])
problems = []
ids = sorted(e["index"] for e in run)
if ids != list(range(n)):
    dup = sorted({i for i in ids if ids.count(i) > 1})
    problems.append(f"episodes.json holds {len(ids)} episodes, want 0..{n-1} once each (repeated: {dup[:10]})")
if sorted(int(r["episode"]) for r in rows) != list(range(n)):
    problems.append(f"episodes.csv holds {len(rows)} rows, want episodes 0..{n-1} once each")
keys = ["start", "goal", "outcome", "steps", "path", "return", "path_length_m", "optimal_length_m"]
same = 0
by_index = {e["index"]: e for e in run}
for r in ref:
    e = by_index.get(r["index"])
    if e is None:
        continue
    diff = [k for k in keys if e[k] != r[k]]
    if diff:
        problems.append(f"episode {r['index']}: {', '.join(diff)} differ")
    else:
        same += 1
print(f"episodes compared: {len(ref)}, identical: {same}")
for p in problems[:10]:
    print("  " + p)
sys.exit(1 if problems else 0)
EOF
)
compare_rc=$?
echo "$compare"
check "every episode logged exactly once, equal to the undisturbed run" '[ "$compare_rc" -eq 0 ]'
check "no node process is left" '! pgrep -f "$tmp/run" >/dev/null'

# Latencies: kill -> the launcher's restart, and kill -> the respawned planner answering
# (its "joined at step" line; a kill between episodes has none).
python3 - "$kill_log" "$tmp/out.txt" <<'EOF'
import re, sys
kills = [l.split() for l in open(sys.argv[1])]
lines = [l.rstrip("\n").split(" ", 1) for l in open(sys.argv[2], errors="replace")]
lines = [(float(t), text) for t, text in (l for l in lines if len(l) == 2)]
def first_after(t0, pattern):
    for t, text in lines:
        if t >= t0 and re.search(pattern, text):
            return t - t0
    return None
restart, answer = [], []
for t, node, pid, *_ in kills:
    t = float(t)
    d = first_after(t, r"\[launch\] respawned " + node + " ")
    if d is not None: restart.append(d)
    if node == "planner":
        a = first_after(t, r"\[planner\].*joined at step")
        nxt = first_after(t + 1e-6, r"\[launch\] respawned planner ")
        if a is not None and (nxt is None or a >= nxt - 0.01): answer.append(a)
def fmt(xs):
    return "n=0" if not xs else f"n={len(xs)} min={min(xs):.3f} mean={sum(xs)/len(xs):.3f} max={max(xs):.3f} s"
print("kills:", ", ".join(f"{n} {sum(1 for k in kills if k[1] == n)}" for n in ("planner", "logger", "chart")))
print("kill -> respawned (launcher, 0.5 s respawn_delay):", fmt(restart))
print("kill -> respawned planner answers the pending step:", fmt(answer))
EOF
[ "$fails" -eq 0 ] || { grep -v "\[logger\] *[0-9]" "$tmp/out.txt" | tail -40; }
echo "respawn: $(( 5 - fails )) passed, $fails failed"
[ "$fails" -eq 0 ]
