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
