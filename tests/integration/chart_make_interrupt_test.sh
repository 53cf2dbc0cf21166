#!/usr/bin/env bash
# `usv chart make` stopped while GMT runs (SIGTERM, as Ctrl-C or a scheduler sends): it ends
# GMT's runs, removes their temporary files and writes no chart; exit 130. Before, the
# temporary folder stayed behind, with the whole mask of a large region in it.
set -u
bin="$1"
. "$(dirname "$0")/lib.sh"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/t"

# The Cyclades at 100 m: 195 tiles, about 13 s of GMT on two cores.
TMPDIR="$tmp/t" "$bin/usv" chart make --region 23.5/25.5/36.8/38.2 --cell 100 -o "$tmp/out/c.yaml" \
  > "$tmp/log" 2>&1 &
pid=$!
for _ in $(seq 1 100); do  # until GMT is running: its tiles' folders exist
  [ -n "$(ls -A "$tmp/t" 2>/dev/null)" ] && break
  sleep 0.05
done
sleep 0.5
kill -TERM "$pid"
wait "$pid"
status=$?
check "exit 130 on SIGTERM" "[ $status -eq 130 ]"
check "it says so" "grep -qF 'usv chart make: interrupted; $tmp/out/c.yaml not written' '$tmp/log'"
check "no chart written" "[ ! -e '$tmp/out/c.yaml' ] && [ ! -e '$tmp/out/c.png' ]"
check "no temporary file left" "[ -z \"\$(ls -A '$tmp/t')\" ]"
check "no GMT run left" "! pgrep -f 'grdlandmask.*$tmp/t' > /dev/null"
[ "$fails" -eq 0 ] || { cat "$tmp/log"; exit 1; }
