#!/usr/bin/env bash
# Bad security input at a node's start: an error naming the path and a non-zero exit under
# Enforce, a warning and an unsecured run under Permissive (a missing keystore or enclave),
# and an error naming the file for a corrupt certificate whatever the strategy.
set -u
bin="$1"
share="$(cd "$(dirname "$0")/../.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/lib.sh"
take_test_domain   # sets $domain, held until this script exits
# The error cases end by themselves; 20 s is for a machine busy with builds, where a start
# alone took 3.7 s.
chart() {  # ENV...: runs a chart node for at most 20 s; sets rc, writes $tmp/err
  env "$@" timeout -s INT 20 "$bin/usv_chart_node" --chart "$share/config/charts/zhoushan.yaml" \
    --domain "$domain" > "$tmp/out" 2> "$tmp/err"
  rc=$?
}
"$bin/usv" security create-keystore "$tmp/ks" > /dev/null

chart ROS_SECURITY_ENABLE=true ROS_SECURITY_KEYSTORE="$tmp/none" ROS_SECURITY_STRATEGY=Enforce
check "Enforce, missing keystore: exit $rc, names it" '[ "$rc" -ne 0 ] && [ "$rc" -ne 124 ] && grep -q "keystore $tmp/none not found" "$tmp/err"'
# Permissive: it runs; stopped once it has published.
env ROS_SECURITY_ENABLE=true ROS_SECURITY_KEYSTORE="$tmp/none" "$bin/usv_chart_node" \
  --chart "$share/config/charts/zhoushan.yaml" --domain "$domain" > "$tmp/out" 2> "$tmp/err" &
node=$!
for _ in $(seq 200); do
  grep -q "published on /usv/chart" "$tmp/out" "$tmp/err" && break
  sleep 0.1
done
kill -INT "$node"
wait "$node"
check "Permissive, missing keystore: warns and runs unsecured" 'grep -q "\[WARN\] security: keystore $tmp/none not found.*running unsecured" "$tmp/err" && grep -q "published on /usv/chart" "$tmp/out" "$tmp/err"'
chart ROS_SECURITY_ENABLE=true ROS_SECURITY_KEYSTORE="$tmp/ks" ROS_SECURITY_STRATEGY=Enforce
check "Enforce, missing enclave: exit $rc, names its folder" '[ "$rc" -ne 0 ] && [ "$rc" -ne 124 ] && grep -q "enclave /usv/chart_node not found: no folder $tmp/ks/enclaves/usv/chart_node" "$tmp/err"'
"$bin/usv" security create-enclave "$tmp/ks" /usv/chart_node > /dev/null
echo garbage > "$tmp/ks/enclaves/usv/chart_node/cert.pem"
chart ROS_SECURITY_ENABLE=true ROS_SECURITY_KEYSTORE="$tmp/ks"
check "corrupt certificate: exit $rc, names the file" '[ "$rc" -ne 0 ] && [ "$rc" -ne 124 ] && grep -q "$tmp/ks/enclaves/usv/chart_node/cert.pem: not a PEM X.509 certificate" "$tmp/err"'
"$bin/usv" security create-enclave "$tmp/ks" /usv/chart_node > /dev/null
sed -i 's|<topic>rt/\*/chart</topic>|<topic>rt/*/cmd</topic>|' "$tmp/ks/enclaves/usv/chart_node/permissions.p7s"
chart ROS_SECURITY_ENABLE=true ROS_SECURITY_KEYSTORE="$tmp/ks" ROS_SECURITY_STRATEGY=Enforce
check "altered permissions: exit $rc, names the file" '[ "$rc" -ne 0 ] && [ "$rc" -ne 124 ] && grep -q "permissions.p7s: its S/MIME signature does not verify" "$tmp/err"'
"$bin/usv" security create-enclave "$tmp/nokeystore" /usv/chart_node > /dev/null 2> "$tmp/err"
rc=$?
check "create-enclave outside a keystore: exit $rc, names the folder" '[ "$rc" -ne 0 ] && grep -q "$tmp/nokeystore: not a keystore" "$tmp/err"'
# Paths the file system refuses (a name over NAME_MAX, 255 bytes) escaped as filesystem_error,
# naming neither the keystore nor the variable; under either strategy they are an error now.
long="$tmp/$(printf 'k%.0s' $(seq 300))"
"$bin/usv" security create-keystore "$long" > /dev/null 2> "$tmp/err"
rc=$?
check "create-keystore in too long a name: exit $rc, names the file" '[ "$rc" -ne 0 ] && [ "$rc" -lt 124 ] && grep -qF "$long/public/ca.cert.pem: cannot be looked up (File name too long)" "$tmp/err"'
"$bin/usv" security create-enclave "$long" /usv/chart_node > /dev/null 2> "$tmp/err"
rc=$?
check "create-enclave in too long a name: exit $rc, names the file" '[ "$rc" -ne 0 ] && [ "$rc" -lt 124 ] && grep -qF "$long/public/ca.cert.pem: cannot be looked up (File name too long)" "$tmp/err"'
echo "not a folder" > "$tmp/notes.txt"
"$bin/usv" security create-keystore "$tmp/notes.txt/ks" > /dev/null 2> "$tmp/err"
rc=$?
check "create-keystore through a file: exit $rc, names the folder" '[ "$rc" -ne 0 ] && [ "$rc" -lt 124 ] && grep -qF "$tmp/notes.txt/ks/public: cannot create (Not a directory)" "$tmp/err"'
chart ROS_SECURITY_ENABLE=true ROS_SECURITY_KEYSTORE="$long"
check "Permissive, keystore name too long: exit $rc, names the variable" '[ "$rc" -ne 0 ] && [ "$rc" -ne 124 ] && grep -qF "ROS_SECURITY_KEYSTORE=$long: cannot look up $long/enclaves (File name too long)" "$tmp/err" && ! grep -q "terminate called" "$tmp/err"'
[ "$fails" -eq 0 ] || cat "$tmp/err"
exit "$fails"
