#pragma once
// Fast DDS's shared-memory transport leaves its files in /dev/shm when a participant is
// killed: the participant's segment `fastrtps_<id>` (a new random id each start, so they
// pile up) and its lock file `fastrtps_<id>_el`, which the owner holds with flock() while
// it lives. This removes the segments whose owner is gone, as `fastdds shm clean` does,
// so a graph that is killed and started again does not fill /dev/shm. Every node calls
// it when it starts. Ports (`fastrtps_port<n>`) are left to Fast DDS, which reuses them
// by number and resets one whose listener is gone.
#include <chrono>
#include <filesystem>

namespace usv::dds {

// Removes every Fast DDS participant segment in `dir` whose `_el` lock no process holds
// and that is older than `min_age` (a participant being created may not hold its lock
// yet). Returns the number of segments removed. Never throws: a file that
// cannot be read or removed is left alone.
int remove_stale_shared_memory(const std::filesystem::path& dir = "/dev/shm",
                               std::chrono::seconds min_age = std::chrono::seconds(2));

}  // namespace usv::dds
