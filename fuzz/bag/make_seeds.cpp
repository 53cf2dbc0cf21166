// Writes a small seed corpus for fuzz_mcap_reader into the folder given as argv[1]: one file
// per compression, with metadata and an attachment, and a truncated copy of each.
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "usv/bag/mcap_writer.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
    return 2;
  }
  using namespace usv::bag;
  const std::string dir = argv[1];
  int k = 0;
  for (const Compression c : {Compression::kNone, Compression::kLz4, Compression::kZstd}) {
    WriterOptions options;
    options.compression = c;
    options.chunk_size = 200;
    const std::string path = dir + "/seed_" + std::to_string(k++) + ".mcap";
    {
      McapWriter w(path, options);
      const std::uint16_t s =
          w.add_schema("a::B", "omgidl", std::string("module a { struct B { double x; }; };"));
      const std::uint16_t ch = w.add_channel(s, "/t", "cdr", {{"durability", "volatile"}});
      const std::uint16_t ch2 = w.add_channel(0, "/u", "cdr");
      w.add_metadata({"run", {{"seed", "1"}}});
      for (int i = 0; i < 12; ++i) {
        std::vector<std::uint8_t> payload(static_cast<std::size_t>(4 + i),
                                          static_cast<std::uint8_t>(i));
        w.write(i % 2 ? ch : ch2, static_cast<Timestamp>(100 - i * 3), 0, payload.data(),
                payload.size());
      }
      w.add_attachment({1, 2, "n.txt", "text/plain", {'x'}});
      w.close();
    }
    std::ifstream in(path, std::ios::binary);
    std::vector<char> bytes(std::istreambuf_iterator<char>(in), {});
    std::ofstream(path + ".cut", std::ios::binary)
        .write(bytes.data(), static_cast<long>(bytes.size() * 2 / 3));
  }
  return 0;
}
