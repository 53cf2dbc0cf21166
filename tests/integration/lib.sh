# Shared pieces of the integration shell tests; source it: . "$(dirname "$0")/lib.sh"

# take_test_domain: sets $domain to a DDS domain that no other test process holds, through
# the lock files of tests/support/test_domain.hpp (flock, so the C++ and shell tests share
# one scheme). The lock is held on descriptor 9 until the calling script exits.
take_test_domain() {
  domain=""
  local i d
  for i in $(seq 0 231); do
    d=$(( 1 + ($$ + i) % 232 ))
    exec 9<>"${TMPDIR:-/tmp}/usv-test-domain-$d.lock" 2>/dev/null || continue
    if flock -n 9; then domain=$d; return 0; fi
    exec 9<&-
  done
  echo "no free DDS domain for the test" >&2
  exit 1
}

# kill_domain_leftovers: SIGKILL to every process of this user whose environment says it runs in
# $domain (usv launch passes ROS_DOMAIN_ID). A node hung inside Fast DDS, deaf to SIGINT, outlives a
# launch that `timeout -k` killed, and would otherwise sit in a domain the next test may take.
kill_domain_leftovers() {
  local p
  for p in $(domain_processes); do
    echo "killing process $p left in domain $domain: $(tr '\0' ' ' < "/proc/$p/cmdline" 2>/dev/null | cut -c1-100)"
    kill -9 "$p" 2>/dev/null
  done
}

# domain_processes: the pids of this user's processes whose environment says they run in
# $domain (ROS_DOMAIN_ID, which usv launch passes to its nodes), this script excluded.
domain_processes() {
  local e p
  for e in /proc/[0-9]*/environ; do
    p="${e#/proc/}"; p="${p%/environ}"
    [ "$p" = "$$" ] && continue
    if { tr '\0' '\n' < "$e"; } 2>/dev/null | grep -qx "ROS_DOMAIN_ID=$domain"; then
      echo "$p"
    fi
  done
}

# check WHAT CONDITION: evaluates CONDITION, prints "ok: WHAT" or "FAIL: WHAT" and counts the
# failures in $fails, so a script reports every broken promise before it exits non-zero.
fails=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; fails=$((fails + 1)); fi; }

# expect_error WHAT TEXT COMMAND...: COMMAND must fail cleanly within 60 s (a non-zero exit
# below 124, so no timeout or signal) with TEXT in its output, and no "terminate called" (an
# exception that escaped). Counts $fails and $pass; prints the output of a failure.
pass=0
expect_error() {
  local what="$1" text="$2"
  shift 2
  local out rc
  out="$(timeout 60 "$@" 2>&1)"
  rc=$?
  if [ "$rc" -eq 0 ] || [ "$rc" -ge 124 ] || ! grep -qF -- "$text" <<<"$out" ||
    grep -qF "terminate called" <<<"$out"; then
    echo "FAIL: $what (exit $rc): expected \"$text\" in:"
    echo "$out" | head -5
    fails=$((fails + 1))
  else
    pass=$((pass + 1))
  fi
}

# launch_demo_with_greedy OUT_DIR LOG: starts `usv launch` of the demo graph (greedy planner,
# episodes without end) in the background on $domain; sets $launcher to its pid.
launch_demo_with_greedy() {
  "$bin/usv" launch "$share/config/launch/demo.yaml" --domain "$domain" --out "$1" \
    planner:="$share/config/planners/greedy.yaml" episodes:=100000 > "$2" 2>&1 &
  launcher=$!
}

# wait_for_logged_episode CSV TRIES: waits (TRIES x 50 ms at most) until the logger has written
# an episode row under the header. The simulator's "episode 0:" line can come first.
wait_for_logged_episode() {
  local _
  for _ in $(seq 1 "$2"); do
    [ "$(wc -l < "$1" 2>/dev/null || echo 0)" -ge 2 ] && return 0
    sleep 0.05
  done
  return 1
}
