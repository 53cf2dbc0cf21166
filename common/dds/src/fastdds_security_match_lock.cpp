// Why this file exists: in Fast DDS 2.9, SecurityManager::match_builtin_endpoints() fills one
// ReaderProxyData and one WriterProxyData that are members of the SecurityManager
// (temp_stateless_reader_proxy_data_, ...), without a lock, and then hands them to the stateless
// (handshake) writer and reader; match_builtin_key_exchange_endpoints() does the same with the
// volatile secure (key exchange) endpoints. They run for each newly discovered participant on
// the thread that received its announcement, with no lock held (PDPListener::onNewCacheChangeAdded
// releases the PDP mutex before PDPSimple::assignRemoteEndpoints ->
// SecurityManager::discovered_participant). Announcements arrive on several receive threads (the
// multicast and unicast metatraffic ports, per transport), so two participants discovered at the
// same moment can overwrite each other's proxy: the handshake writer then never gets one of them
// as a reader, sends it nothing, and that pair never authenticates (PKI-DH resends a request
// every second, forever, to no one). Upstream replaced the members with per-call proxies from a
// pool in 2.10.0 (eProsima/Fast-DDS#3362, commit 824cddc).
//
// This file defines both member functions again, each as a process-wide mutex around the
// library's own definition (found with dlsym(RTLD_NEXT)). Linked into an executable, the
// definitions interpose on the library's: the library calls them through its PLT, and the dynamic
// linker looks in the executable first (as src/fastdds_thread_id_cache.cpp does for another
// function).
//
// Guards: common/dds/CMakeLists.txt compiles it only against a shared Fast DDS 2.9 (the version
// with the race and these signatures), the CMake option USV_FASTDDS_SECURITY_MATCH_LOCK turns it
// off, and USV_FASTDDS_SECURITY_MATCH_LOCK=0 in the environment runs the calls unlocked (only
// counted), to measure the difference (tools/secure_discovery_mesh.sh).
#include <dlfcn.h>
#include <fastdds/rtps/builtin/data/ParticipantProxyData.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "usv/dds/security_match_lock.hpp"

// The library's class, declared with only the members defined here (its header is not installed).
namespace eprosima::fastrtps::rtps::security {

class SecurityManager {
 public:
  void match_builtin_endpoints(const ParticipantProxyData& participant_data);
  void match_builtin_key_exchange_endpoints(const ParticipantProxyData& participant_data);
};

}  // namespace eprosima::fastrtps::rtps::security

namespace {

using eprosima::fastrtps::rtps::GuidPrefix_t;
using eprosima::fastrtps::rtps::ParticipantProxyData;
using eprosima::fastrtps::rtps::security::SecurityManager;
using Original = void (*)(SecurityManager*, const ParticipantProxyData&);

constexpr const char* kMatch = usv::dds::kSecurityMatchSymbol;
constexpr const char* kMatchKeyExchange = usv::dds::kSecurityMatchKeyExchangeSymbol;

const bool lock_enabled = [] {
  const char* v = std::getenv("USV_FASTDDS_SECURITY_MATCH_LOCK");
  return !(v != nullptr && std::strcmp(v, "0") == 0);
}();

// One function and its own lock. Each function races only with itself (each fills its own
// members), and one lock for both deadlocks: the stateless listener holds the handshake reader's
// mutex when it reaches match_builtin_key_exchange_endpoints, and match_builtin_endpoints, on a
// discovery thread, needs that mutex (seen: with one lock, 18 participants authenticated 0-4
// peers). An overlap is a second thread entering the same function.
struct Site {
  explicit Site(Original original) : f(original) {}
  Original f;
  std::mutex mutex;  // the lock itself
  // Who is inside, for the overlap count (under state_mutex, taken only briefly).
  std::mutex state_mutex;
  int inside = 0;
  GuidPrefix_t current;  // the participant whose match runs in the library's function
};

std::atomic<long> calls{0}, overlaps{0};
std::mutex overlaps_mutex;
std::vector<std::pair<GuidPrefix_t, GuidPrefix_t>> overlap_pairs;  // (entering, inside)

// The library's definition. Without it a secured participant cannot match anyone, so its
// absence (a libfastrtps other than the 2.9 this was built for) stops the process loudly.
Original original(const char* symbol) {
  void* f = dlsym(RTLD_NEXT, symbol);
  if (f == nullptr) {
    std::fprintf(stderr,
                 "usv: Fast DDS's %s was not found (%s); rebuild with "
                 "-DUSV_FASTDDS_SECURITY_MATCH_LOCK=OFF for this libfastrtps\n",
                 symbol, dlerror());
    std::abort();
  }
  return reinterpret_cast<Original>(f);
}

void run(Site& site, SecurityManager* self, const ParticipantProxyData& data) {
  {
    std::lock_guard<std::mutex> state(site.state_mutex);
    site.current = data.m_guid.guidPrefix;
  }
  site.f(self, data);
}

void call(Site& site, SecurityManager* self, const ParticipantProxyData& data) {
  calls.fetch_add(1, std::memory_order_relaxed);
  {
    std::lock_guard<std::mutex> state(site.state_mutex);
    if (site.inside++ > 0) {
      overlaps.fetch_add(1, std::memory_order_relaxed);
      std::lock_guard<std::mutex> lock(overlaps_mutex);
      overlap_pairs.emplace_back(data.m_guid.guidPrefix, site.current);
    }
  }
  if (lock_enabled) {
    std::lock_guard<std::mutex> lock(site.mutex);
    run(site, self, data);
  } else {
    run(site, self, data);
  }
  std::lock_guard<std::mutex> state(site.state_mutex);
  --site.inside;
}

}  // namespace

namespace usv::dds {

SecurityMatchStats security_match_stats() { return {calls.load(), overlaps.load()}; }

std::vector<std::string> security_match_overlaps() {
  std::lock_guard<std::mutex> lock(overlaps_mutex);
  std::vector<std::string> out;
  for (const auto& [entering, inside] : overlap_pairs) {
    std::ostringstream line;
    line << entering << ' ' << inside;
    out.push_back(line.str());
  }
  return out;
}

bool security_match_lock_enabled() { return lock_enabled; }

}  // namespace usv::dds

namespace eprosima::fastrtps::rtps::security {

void SecurityManager::match_builtin_endpoints(const ParticipantProxyData& participant_data) {
  static Site site(original(kMatch));
  call(site, this, participant_data);
}

void SecurityManager::match_builtin_key_exchange_endpoints(
    const ParticipantProxyData& participant_data) {
  static Site site(original(kMatchKeyExchange));
  call(site, this, participant_data);
}

}  // namespace eprosima::fastrtps::rtps::security
