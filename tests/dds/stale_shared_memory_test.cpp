// Stale Fast DDS segments: removed when their owner is gone, kept while it lives.
#include "usv/dds/stale_shared_memory.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <fstream>
#include <vector>

#include "support/temp_dir.hpp"

namespace usv::dds {
namespace {

namespace fs = std::filesystem;

// A segment and its lock file, last written `age` ago.
void make_segment(const fs::path& dir, const std::string& name, std::chrono::seconds age) {
  for (const auto& f : {name, name + "_el"}) {
    std::ofstream(dir / f) << "x";
    fs::last_write_time(dir / f, fs::file_time_type::clock::now() - age);
  }
}

TEST(StaleSharedMemory, RemovesASegmentWhoseLockNobodyHolds) {
  usv::testing::TempDir dir;
  make_segment(dir.path(), "fastrtps_00000000deadbeef", std::chrono::seconds(60));
  EXPECT_EQ(remove_stale_shared_memory(dir.path()), 1);
  EXPECT_FALSE(fs::exists(dir.path() / "fastrtps_00000000deadbeef"));
  EXPECT_FALSE(fs::exists(dir.path() / "fastrtps_00000000deadbeef_el"));
}

TEST(StaleSharedMemory, KeepsASegmentWhoseOwnerHoldsItsLock) {
  usv::testing::TempDir dir;
  make_segment(dir.path(), "fastrtps_1111111111111111", std::chrono::seconds(60));
  const int fd = ::open((dir.path() / "fastrtps_1111111111111111_el").c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);  // as a live participant holds it
  EXPECT_EQ(remove_stale_shared_memory(dir.path()), 0);
  EXPECT_TRUE(fs::exists(dir.path() / "fastrtps_1111111111111111"));
  ::close(fd);
  EXPECT_EQ(remove_stale_shared_memory(dir.path()), 1);  // its owner gone
}

TEST(StaleSharedMemory, KeepsAYoungSegmentAPortAndOtherFiles) {
  usv::testing::TempDir dir;
  make_segment(dir.path(), "fastrtps_2222222222222222", std::chrono::seconds(0));  // being created
  make_segment(dir.path(), "fastrtps_port7411", std::chrono::seconds(60));
  std::ofstream(dir.path() / "other_el") << "x";
  EXPECT_EQ(remove_stale_shared_memory(dir.path()), 0);
  EXPECT_TRUE(fs::exists(dir.path() / "fastrtps_2222222222222222"));
  EXPECT_TRUE(fs::exists(dir.path() / "fastrtps_port7411"));
  EXPECT_TRUE(fs::exists(dir.path() / "other_el"));
}

// A port as Fast DDS leaves it: the port, its lock and its semaphore, written `age` ago.
void make_port(const fs::path& dir, int port, std::chrono::seconds age) {
  const std::string base = "fastrtps_port" + std::to_string(port);
  for (const auto& f : {base, base + "_el", "sem." + base + "_mutex"}) {
    std::ofstream(dir / f) << "x";
    fs::last_write_time(dir / f, fs::file_time_type::clock::now() - age);
  }
}

// A fake /proc with one process whose memory map lists `mapped`.
fs::path fake_proc(const fs::path& root, const std::vector<std::string>& mapped) {
  fs::create_directories(root / "4242");
  fs::create_directories(root / "self_not_a_pid");
  std::ofstream maps(root / "4242" / "maps");
  maps << "7f0000000000-7f0000001000 r--p 00000000 00:05 1 /usr/lib/libc.so.6\n";
  for (const auto& m : mapped)
    maps << "7f0000002000-7f0000003000 rw-s 00000000 00:19 7 " << m << "\n";
  return root;
}

TEST(ZombiePorts, RemovesAPortWhoseListenerIsGoneAndThatNobodyMaps) {
  usv::testing::TempDir dir;
  const fs::path shm = dir.path() / "shm";
  fs::create_directories(shm);
  make_port(shm, 7411, std::chrono::seconds(60));
  const ZombiePorts z =
      clean_zombie_ports(shm, std::chrono::seconds(2), fake_proc(dir.path() / "proc", {}));
  EXPECT_EQ(z.removed, 1);
  EXPECT_TRUE(z.still_mapped.empty());
  EXPECT_TRUE(fs::is_empty(shm));
}

TEST(ZombiePorts, KeepsAndReportsAZombieThatALiveWriterStillMaps) {
  usv::testing::TempDir dir;
  const fs::path shm = dir.path() / "shm";
  fs::create_directories(shm);
  make_port(shm, 7413, std::chrono::seconds(60));
  make_port(shm, 7415, std::chrono::seconds(60));  // mapped only as a file since deleted
  const fs::path proc = fake_proc(
      dir.path() / "proc",
      {(shm / "fastrtps_port7413").string(), (shm / "fastrtps_port7415").string() + " (deleted)"});
  const ZombiePorts z = clean_zombie_ports(shm, std::chrono::seconds(2), proc);
  EXPECT_EQ(z.removed, 1);
  EXPECT_EQ(z.still_mapped, std::vector<int>{7413});
  EXPECT_TRUE(fs::exists(shm / "fastrtps_port7413"));
  EXPECT_TRUE(fs::exists(shm / "sem.fastrtps_port7413_mutex"));
  EXPECT_FALSE(fs::exists(shm / "fastrtps_port7415"));
}

TEST(ZombiePorts, LeavesALiveListenersPortAYoungPortAndASegment) {
  usv::testing::TempDir dir;
  const fs::path shm = dir.path() / "shm";
  fs::create_directories(shm);
  make_port(shm, 7417, std::chrono::seconds(60));
  make_port(shm, 7419, std::chrono::seconds(0));  // being created: its lock not taken yet
  make_segment(shm, "fastrtps_00000000deadbeef", std::chrono::seconds(60));
  const int fd = ::open((shm / "fastrtps_port7417_el").c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);  // as its live listener holds it
  const ZombiePorts z =
      clean_zombie_ports(shm, std::chrono::seconds(2), fake_proc(dir.path() / "proc", {}));
  ::close(fd);
  EXPECT_EQ(z.removed, 0);
  EXPECT_TRUE(z.still_mapped.empty());
  EXPECT_TRUE(fs::exists(shm / "fastrtps_port7417"));
  EXPECT_TRUE(fs::exists(shm / "fastrtps_port7419"));
  EXPECT_TRUE(fs::exists(shm / "fastrtps_00000000deadbeef"));
}

TEST(ZombiePorts, APortBelongsToTheDomainOfFastDdsDefaultPortNumbers) {
  EXPECT_TRUE(is_port_of_domain(7400, 0));
  EXPECT_TRUE(is_port_of_domain(7649, 0));
  EXPECT_FALSE(is_port_of_domain(7650, 0));
  EXPECT_TRUE(is_port_of_domain(7650, 1));
  EXPECT_TRUE(is_port_of_domain(55162, 191));
  EXPECT_FALSE(is_port_of_domain(55162, 190));
}

TEST(StaleSharedMemory, AMissingFolderIsNothingToClean) {
  EXPECT_EQ(remove_stale_shared_memory("/no/such/folder"), 0);
  EXPECT_EQ(clean_zombie_ports("/no/such/folder").removed, 0);
}

}  // namespace
}  // namespace usv::dds
