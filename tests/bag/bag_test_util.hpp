#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "support/temp_dir.hpp"
#include "usv/bag/mcap_writer.hpp"

namespace usv::bag::testing {

using TempDir = usv::testing::TempDir;

inline std::vector<std::uint8_t> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {});
}

inline void write_bytes(const std::string& path, const std::vector<std::uint8_t>& bytes,
                        std::size_t count = SIZE_MAX) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(std::min(count, bytes.size())));
}

inline void put_le(std::vector<std::uint8_t>& bytes, std::size_t at, std::uint64_t v, int n) {
  for (int i = 0; i < n; ++i) bytes[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

inline std::uint64_t get_le(const std::vector<std::uint8_t>& bytes, std::size_t at, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(bytes[at + i]) << (8 * i);
  return v;
}

// Writes a small two-topic file: `count` messages, payloads that depend on the index, log times
// that go backwards now and then (so log-time order differs from file order within a chunk).
inline std::vector<Message> write_sample(const std::string& path, WriterOptions options,
                                         int count = 60) {
  McapWriter w(path, options);
  const std::uint16_t schema = w.add_schema("usv_msgs::msg::State", "omgidl",
                                            std::string("module usv_msgs { module msg { "
                                                        "struct State { double x; }; }; };"));
  const std::uint16_t a = w.add_channel(schema, "/usv/state", "cdr", {{"durability", "volatile"}});
  const std::uint16_t b =
      w.add_channel(schema, "/usv/cmd", "cdr", {{"durability", "transient_local"}});
  std::vector<Message> written;
  for (int i = 0; i < count; ++i) {
    Message m;
    m.channel_id = (i % 3 == 0) ? b : a;
    m.sequence = static_cast<std::uint32_t>(i);
    m.log_time =
        1'000'000'000ull + static_cast<std::uint64_t>(i) * 1000 - ((i % 7 == 3) ? 1500 : 0);
    m.publish_time = m.log_time - 10;
    m.data.resize(static_cast<std::size_t>(8 + (i * 13) % 40));
    for (std::size_t k = 0; k < m.data.size(); ++k) {
      m.data[k] = static_cast<std::uint8_t>(i * 31 + static_cast<int>(k));
    }
    w.write(m);
    written.push_back(m);
  }
  w.close();
  return written;
}

inline bool same_message(const Message& a, const Message& b) {
  return a.channel_id == b.channel_id && a.sequence == b.sequence && a.log_time == b.log_time &&
         a.publish_time == b.publish_time && a.data == b.data;
}

}  // namespace usv::bag::testing
