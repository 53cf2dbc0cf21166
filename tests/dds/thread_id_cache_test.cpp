// The thread-id cache that stands in for Debian Fast DDS's WriterProxy::get_thread_id()
// (common/dds/src/fastdds_thread_id_cache.cpp): it must give the kernel's id on every thread
// and in a forked child, and the library's own calls must reach it.
#include <dlfcn.h>
#include <elf.h>
#include <link.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "usv/dds/thread_id_cache.hpp"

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
  void* found = dlsym(RTLD_DEFAULT, kSymbol);
  ASSERT_NE(found, nullptr);
  // In the same object as this test's own code, i.e. not in libfastrtps.
  Dl_info found_in{}, test_in{};
  ASSERT_NE(dladdr(found, &found_in), 0);
  ASSERT_NE(dladdr(reinterpret_cast<void*>(&kernel_thread_id), &test_in), 0);
  EXPECT_EQ(found_in.dli_fbase, test_in.dli_fbase) << "the symbol resolves into " << found_in.dli_fname;
}

// And the library calls it through its PLT (no -Bsymbolic binding to its own copy): it has a
// jump-slot relocation for the symbol, and no DT_SYMBOLIC.
struct PltCheck {
  bool found_library = false;
  bool symbolic = false;
  bool has_jump_slot = false;
};

int inspect(struct dl_phdr_info* object, size_t, void* data) {
  auto& check = *static_cast<PltCheck*>(data);
  if (!object->dlpi_name || !std::strstr(object->dlpi_name, "libfastrtps.so")) return 0;
  check.found_library = true;
  const ElfW(Dyn)* dynamic = nullptr;
  for (int i = 0; i < object->dlpi_phnum; ++i) {
    if (object->dlpi_phdr[i].p_type == PT_DYNAMIC) {
      dynamic = reinterpret_cast<const ElfW(Dyn)*>(object->dlpi_addr + object->dlpi_phdr[i].p_vaddr);
    }
  }
  if (!dynamic) return 1;
  const ElfW(Rela)* jmprel = nullptr;
  std::size_t pltrelsz = 0;
  const ElfW(Sym)* symtab = nullptr;
  const char* strtab = nullptr;
  for (const ElfW(Dyn)* d = dynamic; d->d_tag != DT_NULL; ++d) {
    // glibc has already relocated these d_ptr entries to addresses.
    switch (d->d_tag) {
      case DT_JMPREL: jmprel = reinterpret_cast<const ElfW(Rela)*>(d->d_un.d_ptr); break;
      case DT_PLTRELSZ: pltrelsz = d->d_un.d_val; break;
      case DT_SYMTAB: symtab = reinterpret_cast<const ElfW(Sym)*>(d->d_un.d_ptr); break;
      case DT_STRTAB: strtab = reinterpret_cast<const char*>(d->d_un.d_ptr); break;
      case DT_SYMBOLIC: check.symbolic = true; break;
      case DT_FLAGS: check.symbolic = check.symbolic || (d->d_un.d_val & DF_SYMBOLIC); break;
      default: break;
    }
  }
  if (!jmprel || !symtab || !strtab) return 1;
  for (std::size_t i = 0; i < pltrelsz / sizeof(ElfW(Rela)); ++i) {
    const ElfW(Sym)& sym = symtab[ELF64_R_SYM(jmprel[i].r_info)];
    if (std::strcmp(strtab + sym.st_name, kSymbol) == 0) check.has_jump_slot = true;
  }
  return 1;
}

TEST(ThreadIdCache, FastDdsReachesTheFunctionThroughItsPlt) {
  ASSERT_TRUE(fast_dds_loaded());
  PltCheck check;
  dl_iterate_phdr(inspect, &check);
  ASSERT_TRUE(check.found_library) << "libfastrtps is not loaded";
  EXPECT_FALSE(check.symbolic);
  EXPECT_TRUE(check.has_jump_slot) << "libfastrtps calls " << kSymbol << " directly";
}

}  // namespace
