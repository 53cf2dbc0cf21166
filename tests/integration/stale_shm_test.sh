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
start_chart_node() {  # sets pid; writes the segments the new node made to $tmp/new
  local before after
  before="$(segments)"
  "$bin/usv_chart_node" --chart "$share/config/charts/zhoushan.yaml" --domain "$domain" >/dev/null 2>&1 &
  pid=$!
  for _ in $(seq 50); do
    after="$(segments)"
    [ "$after" != "$before" ] && break
    sleep 0.1
  done
  comm -13 <(echo "$before") <(echo "$after") > "$tmp/new"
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
