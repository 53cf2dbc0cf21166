#pragma once
// Fast DDS's shared-memory transport leaves its files in /dev/shm when a participant is
// killed: the participant's segment `fastrtps_<id>` (a new random id each start, so they
// pile up) and its lock file `fastrtps_<id>_el`, which the owner holds with flock() while
// it lives. This removes the segments whose owner is gone, as `fastdds shm clean` does,
// so a graph that is killed and started again does not fill /dev/shm. Every node calls
// it when it starts. Ports (`fastrtps_port<n>`) are handled by clean_zombie_ports below.
#include <chrono>
#include <filesystem>
#include <vector>

namespace usv::dds {

// Removes every Fast DDS participant segment in `dir` whose `_el` lock no process holds
// and that is older than `min_age` (a participant being created may not hold its lock
// yet). Returns the number of segments removed. Never throws: a file that
// cannot be read or removed is left alone.
int remove_stale_shared_memory(const std::filesystem::path& dir = "/dev/shm",
                               std::chrono::seconds min_age = std::chrono::seconds(2));

// A port `fastrtps_port<n>` is where one participant listens (its lock file
// `fastrtps_port<n>_el`, its semaphore `sem.fastrtps_port<n>_mutex`); the others map it to
// write to it. When its listener is killed, the port is a zombie. The next participant that
// takes the dead one's participant id opens the same port, and Fast DDS 2.9 recreates it
// while the live writers keep writing into the old one: nothing reaches the new
// participant over shared memory (eProsima/Fast-DDS#4728, fixed after 2.9).
struct ZombiePorts {
  int removed = 0;  // zombies no live process mapped: removed, as `fastdds shm clean` does
  std::vector<int> still_mapped;  // zombies a live process still maps: left, not to be opened again
};

// Finds the zombie ports in `dir` older than `min_age`, reading every process's memory map
// under `proc` to tell the two kinds apart. Never throws.
ZombiePorts clean_zombie_ports(const std::filesystem::path& dir = "/dev/shm",
                               std::chrono::seconds min_age = std::chrono::seconds(2),
                               const std::filesystem::path& proc = "/proc");

// True if `port` is one of domain `domain_id`'s ports under Fast DDS's default port numbers
// (7400 + 250 x domain, 250 ports per domain).
bool is_port_of_domain(int port, int domain_id);

}  // namespace usv::dds
