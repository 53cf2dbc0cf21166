#!/usr/bin/env bash
# A node killed with SIGKILL leaves its Fast DDS segment in /dev/shm; the next node that
# starts removes it (usv::dds::remove_stale_shared_memory), and keeps a live node's.
set -u
bin="$1"
share="$(cd "$(dirname "$0")/../.." && pwd)"
domain=$((150 + $$ % 50))
segments() { ls /dev/shm 2>/dev/null | grep -E '^fastrtps_[0-9a-f]{16}$' | sort; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
# The segments a process maps (its own: alone on its domain it maps nobody else's), so
# other processes' nodes starting on this machine at the same time are not taken for its.
own_segments() {
  grep -oE '/dev/shm/fastrtps_[0-9a-f]{16}$' "/proc/$1/maps" 2>/dev/null | sed 's|/dev/shm/||' | sort -u
}
start_chart_node() {  # sets pid; writes the segments the new node made to $tmp/new
  "$bin/usv_chart_node" --chart "$share/config/charts/zhoushan.yaml" --domain "$domain" >/dev/null 2>&1 &
  pid=$!
  : > "$tmp/new"
  for _ in $(seq 100); do
    own_segments "$pid" > "$tmp/new"
    [ -s "$tmp/new" ] && break
    sleep 0.1
  done
}

start_chart_node
killed="$(cat "$tmp/new")"
killed_pid=$pid
[ -n "$killed" ] || { echo "FAIL: the first chart node made no segment in /dev/shm"; kill -9 $killed_pid; exit 1; }
kill -9 "$killed_pid"
wait "$killed_pid" 2>/dev/null
start_chart_node
live="$(cat "$tmp/new")"
live_pid=$pid
sleep 2.5  # older than remove_stale_shared_memory's minimum age
start_chart_node
third_pid=$pid
sleep 0.5
fails=0
for s in $killed; do
  if [ -e "/dev/shm/$s" ] || [ -e "/dev/shm/${s}_el" ]; then echo "FAIL: $s of the killed node is still in /dev/shm"; fails=1; fi
done
for s in $live; do
  [ -e "/dev/shm/$s" ] || { echo "FAIL: $s of a live node was removed"; fails=1; }
done
kill -INT "$live_pid" "$third_pid"
wait "$live_pid" "$third_pid" 2>/dev/null
[ "$fails" -eq 0 ] && echo "stale shm: the killed node's segment ($killed) was removed, the live node's kept"
exit "$fails"
