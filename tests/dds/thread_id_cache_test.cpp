// The thread-id cache that stands in for Debian Fast DDS's WriterProxy::get_thread_id()
// (common/dds/src/fastdds_thread_id_cache.cpp): it must give the kernel's id on every thread
// and in a forked child, and the library's own calls must reach it.
#include "usv/dds/thread_id_cache.hpp"

#include <dlfcn.h>
#include <gtest/gtest.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <string>
#include <thread>
#include <vector>

#include "plt_check.hpp"

namespace {

constexpr const char* kSymbol = "_ZNK8eprosima8fastrtps4rtps11WriterProxy13get_thread_idEv";

int kernel_thread_id() { return static_cast<int>(syscall(SYS_gettid)); }

TEST(ThreadIdCache, GivesTheKernelsIdOnEveryThread) {
  EXPECT_EQ(usv::dds::cached_thread_id(), kernel_thread_id());
  EXPECT_EQ(usv::dds::cached_thread_id(), kernel_thread_id());  // from the cache now
  std::vector<int> cached(4), kernel(4);
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i) {
    threads.emplace_back([&, i] {
      usv::dds::cached_thread_id();
      cached[i] = usv::dds::cached_thread_id();
      kernel[i] = kernel_thread_id();
    });
  }
  for (auto& t : threads) t.join();
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(cached[i], kernel[i]) << "thread " << i;
    EXPECT_NE(cached[i], kernel_thread_id()) << "thread " << i;
  }
}

// A child made by fork() without exec() starts with a copy of the parent thread's cache.
TEST(ThreadIdCache, GivesAForkedChildItsOwnId) {
  const int parent = usv::dds::cached_thread_id();
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const int id = usv::dds::cached_thread_id();
    _exit(id == kernel_thread_id() && id != parent ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "the child's cached id was not its own";
}

// Makes this executable need libfastrtps, as every DDS program of ours does.
bool fast_dds_loaded() {
  return eprosima::fastdds::dds::DomainParticipantFactory::get_instance() != nullptr;
}

// The dynamic linker's global lookup, which binds the library's calls, finds our definition.
TEST(ThreadIdCache, FastDdsCallsBindToThisExecutablesDefinition) {
  ASSERT_TRUE(fast_dds_loaded());
  ASSERT_NE(dlsym(RTLD_DEFAULT, kSymbol), nullptr);
  EXPECT_TRUE(
      usv::testing::resolves_into_object_of(kSymbol, reinterpret_cast<void*>(&kernel_thread_id)))
      << "the symbol resolves into another object than this test's";
}

// And the library calls it through its PLT (no -Bsymbolic binding to its own copy): it has a
// jump-slot relocation for the symbol, and no DT_SYMBOLIC.
TEST(ThreadIdCache, FastDdsReachesTheFunctionThroughItsPlt) {
  ASSERT_TRUE(fast_dds_loaded());
  const auto check = usv::testing::check_plt("libfastrtps.so", kSymbol);
  ASSERT_TRUE(check.found_library) << "libfastrtps is not loaded";
  EXPECT_FALSE(check.symbolic);
  EXPECT_TRUE(check.has_jump_slot) << "libfastrtps calls " << kSymbol << " directly";
}

}  // namespace
