// Stale Fast DDS segments: removed when their owner is gone, kept while it lives.
#include "usv/dds/stale_shared_memory.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <fstream>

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

TEST(StaleSharedMemory, AMissingFolderIsNothingToClean) {
  EXPECT_EQ(remove_stale_shared_memory("/no/such/folder"), 0);
}

}  // namespace
}  // namespace usv::dds
