// libFuzzer target for the MCAP reader: any input must either read or fail with McapError.
// Build and run: see common/bag/README.md ("Fuzzing").
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <string>

#include "usv/bag/bag_tools.hpp"
#include "usv/bag/mcap_error.hpp"
#include "usv/bag/mcap_reader.hpp"

namespace {

// The reader takes a path; a memfd seen through /proc keeps each run off the disk.
int input_fd() {
  static const int fd = ::memfd_create("mcap_fuzz_input", 0);
  return fd;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const int fd = input_fd();
  if (fd < 0 || ::ftruncate(fd, 0) != 0) std::abort();
  for (std::size_t done = 0; done < size;) {
    const ssize_t n = ::pwrite(fd, data + done, size - done, static_cast<off_t>(done));
    if (n <= 0) std::abort();
    done += static_cast<std::size_t>(n);
  }
  const std::string path = "/proc/self/fd/" + std::to_string(fd);
  usv::bag::ReaderOptions options;
  options.max_chunk_uncompressed_size = 1 << 22;  // keep far below libFuzzer's RSS limit
  for (const bool linear : {false, true}) {
    options.force_linear_scan = linear;
    try {
      usv::bag::McapReader reader(path, options);
      reader.read_messages({}, usv::bag::ReadOrder::kLogTime);
      reader.read_metadata();
      reader.read_attachments();
    } catch (const usv::bag::McapError&) {
      // The expected way to reject a bad file.
    }
  }
  // Any other exception escapes and libFuzzer reports it as a crash.
  return 0;
}
