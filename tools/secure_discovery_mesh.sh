#!/usr/bin/env bash
# Endpoint discovery among N participants on one host, secured or not, with no graph node in
# the way: N security_probe processes (tests/integration/security_probe.cpp) each create one
# /usv/cmd writer and count, after SECONDS, the remote participants they saw announced, those
# they authenticated and the endpoints they discovered. A full mesh is N-1 of each. This
# isolates the stall of secured fleets (issue 12): under DDS Security, Fast DDS 2.9 left some
# pairs of participants unauthenticated, and so blind to each other's endpoints, by a race that
# common/dds/src/fastdds_security_match_lock.cpp works around (USV_FASTDDS_SECURITY_MATCH_LOCK=0
# in the environment shows it again).
#   tools/secure_discovery_mesh.sh BIN N SECONDS [secure]
# Exits 0 only for a full mesh (test security.mesh); secured, it names each pair that did not
# authenticate.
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
if grep -q '^match_lock=' "$tmp"/*.txt 2>/dev/null; then
  echo "security match lock       (count x value): $(hist match_lock)"
  echo "overlapping match calls   (count x value): $(hist match_overlaps)"
fi
aborted=$(grep -l 'terminate called' "$tmp"/*.err 2>/dev/null | wc -l)
hung=$(( n - $(cat "$tmp"/*.txt | grep -c '^written=') ))
echo "aborted: $aborted  hung (killed): $hung"
# Every pair of finished probes that did not authenticate each other both ways. PKI-DH's
# initiator is the participant with the smaller GUID (Fast DDS 2.9 PKIDH::validate_remote_identity);
# the prefixes print as fixed-width hex, so string order is GUID order. "overlap yes": that side's
# Fast DDS matched the other's builtin security endpoints while another thread did the same for a
# third participant (common/dds/src/fastdds_security_match_lock.cpp).
[ "$secure" = secure ] && awk '
  FNR == 1 { f++ }
  /^self=/ { self[f] = substr($0, 6) }
  /^seen=/ { split(substr($0, 6), a, " "); seen[f, a[1]] = a[2] }
  /^auth=/ { split(substr($0, 6), a, " "); auth[f, a[1]] = a[2] }
  /^overlap=/ { split(substr($0, 9), a, " "); ov[f, a[1]] = 1; ov[f, a[2]] = 1 }
  END {
    for (i = 1; i <= f; i++) for (j = i + 1; j <= f; j++) {
      if (!(i in self) || !(j in self)) continue
      x = self[i] < self[j] ? i : j; y = x == i ? j : i
      if (((x, self[y]) in auth) && ((y, self[x]) in auth)) continue
      printf "unauthenticated pair: initiator %s (saw at %s, auth at %s, overlap %s)  replier %s (saw at %s, auth at %s, overlap %s)\n",
        self[x], ((x, self[y]) in seen) ? seen[x, self[y]] : "-", ((x, self[y]) in auth) ? auth[x, self[y]] : "-",
        ((x, self[y]) in ov) ? "yes" : "no",
        self[y], ((y, self[x]) in seen) ? seen[y, self[x]] : "-", ((y, self[x]) in auth) ? auth[y, self[x]] : "-",
        ((y, self[x]) in ov) ? "yes" : "no"
    }
  }' "$tmp"/*.txt

# Exit status: 0 for a full mesh (every probe finished and found all N-1 peers' endpoints, and,
# secured, authenticated all N-1), 1 otherwise, so that a test can run this tool as it is.
full=$(( n - 1 ))
[ "$aborted" -eq 0 ] && [ "$hung" -eq 0 ] &&
  [ "$(sed -n 's/^endpoints=//p' "$tmp"/*.txt | grep -vcx "$full")" -eq 0 ] &&
  { [ "$secure" != secure ] || [ "$(sed -n 's/^authenticated=//p' "$tmp"/*.txt | grep -vcx "$full")" -eq 0 ]; }
