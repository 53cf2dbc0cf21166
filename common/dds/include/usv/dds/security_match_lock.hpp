#pragma once
// The lock around Fast DDS 2.9's SecurityManager::match_builtin_endpoints and
// match_builtin_key_exchange_endpoints (see src/fastdds_security_match_lock.cpp for why).
// Built only where USV_HAS_FASTDDS_SECURITY_MATCH_LOCK is defined.

#include <string>
#include <vector>

namespace usv::dds {

// The mangled names of the two functions in libfastrtps 2.9 (the lock finds the library's own
// definitions by them; the tests check that both resolve to ours).
inline constexpr const char* kSecurityMatchSymbol =
    "_ZN8eprosima8fastrtps4rtps8security15SecurityManager23match_builtin_endpointsERKNS1_"
    "20ParticipantProxyDataE";
inline constexpr const char* kSecurityMatchKeyExchangeSymbol =
    "_ZN8eprosima8fastrtps4rtps8security15SecurityManager36match_builtin_key_exchange_"
    "endpointsERKNS1_20ParticipantProxyDataE";

// What the interposed functions saw since the process started.
struct SecurityMatchStats {
  long calls = 0;     // calls of either function
  long overlaps = 0;  // calls that found another thread in the same function (waited when locked)
};
SecurityMatchStats security_match_stats();

// Each overlap: "ENTERING INSIDE", the GUID prefixes of the remote participant whose call came
// in and of the one whose call (of the same function) was running.
std::vector<std::string> security_match_overlaps();

// False when USV_FASTDDS_SECURITY_MATCH_LOCK=0 was in the environment at start-up: the calls
// then run unserialised, as in the library, and are only counted.
bool security_match_lock_enabled();

}  // namespace usv::dds
