#!/usr/bin/env bash
# Endpoint discovery among N participants on one host, secured or not, with no graph node in
# the way: N security_probe processes (tests/integration/security_probe.cpp) each create one
# /usv/cmd writer and count, after SECONDS, the remote participants they saw announced, those
# they authenticated and the endpoints they discovered. A full mesh is N-1 of each. This
# isolates the stall of secured fleets (issue 12): under DDS Security, Fast DDS 2.9 leaves some
# pairs of participants unauthenticated, and so blind to each other's endpoints.
#   tools/secure_discovery_mesh.sh BIN N SECONDS [secure]
# Environment: KEYSTORE (default: a fresh one from `usv security` in a temp dir), and what the
# nodes honour (FASTDDS_BUILTIN_TRANSPORTS=UDPv4, ...). A probe that does not exit within
# SECONDS + 15 s is killed and counted as hung.
set -u
bin="$1"; n="$2"; seconds="$3"; secure="${4:-}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
domain=""
for i in $(seq 0 231); do  # a domain no other test holds (tests/support/test_domain.hpp)
  d=$(( 1 + ($$ + i) % 232 ))
  exec 9<>"${TMPDIR:-/tmp}/usv-test-domain-$d.lock" 2>/dev/null || continue
  if flock -n 9; then domain=$d; break; fi
  exec 9<&-
done
[ -n "$domain" ] || { echo "no free DDS domain" >&2; exit 1; }
envs=()
if [ "$secure" = secure ]; then
  ks="${KEYSTORE:-$tmp/keystore}"
  if [ -z "${KEYSTORE:-}" ]; then
    "$bin/usv" security create-keystore "$ks" > /dev/null &&
      "$bin/usv" security create-enclave "$ks" /usv/player > /dev/null || exit 1
  fi
  # The player's enclave may publish every topic: each probe's writer is allowed.
  envs=(ROS_SECURITY_ENABLE=true ROS_SECURITY_KEYSTORE="$ks" ROS_SECURITY_STRATEGY=Enforce
        ROS_SECURITY_ENCLAVE_OVERRIDE=/usv/player)
fi
for i in $(seq 1 "$n"); do
  env "${envs[@]}" timeout -s KILL $((${seconds%.*} + 15)) "$bin/security_probe" "$domain" "$seconds" \
    > "$tmp/$i.txt" 2> "$tmp/$i.err" &
done
wait
hist() { sed -n "s/^$1=//p" "$tmp"/*.txt | sort -n | uniq -c | awk '{printf "%sx%s ", $1, $2}'; }
echo "N=$n ${secure:-unsecured} ${seconds}s domain $domain"
echo "participants discovered (count x value): $(hist participants)"
echo "authenticated           (count x value): $(hist authenticated)"
echo "endpoints discovered    (count x value): $(hist endpoints)"
echo "aborted: $(grep -l 'terminate called' "$tmp"/*.err 2>/dev/null | wc -l)  hung (killed): $(( n - $(cat "$tmp"/*.txt | grep -c '^written=') ))"
