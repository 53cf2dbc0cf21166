// Writes MCAP files the way the recorder will (omgidl schemas, CDR payloads as Fast DDS 2.9
// serialises them, QoS in channel metadata) and has the official Node.js packages read them:
// @mcap/core (indexed and streaming readers, CRCs checked), @mcap/support (zstd/lz4) and
// @foxglove/omgidl-serialization (the decoder Foxglove uses for omgidl). The CDR bytes are
// written by hand here so the test pins the wire layout rather than trusting a generator.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "bag_test_util.hpp"
#include "usv/bag/channel_qos.hpp"
#include "usv/bag/mcap_writer.hpp"

namespace usv::bag {
namespace {

using nlohmann::json;

// XCDR1 (plain CDR) little endian, as Fast DDS 2.9 writes by default: encapsulation header
// 00 01 00 00, then each primitive aligned to its size (8 for 64-bit types) counted from the
// first byte after the header; strings are uint32 length including the NUL, bytes, NUL.
class CdrWriter {
 public:
  CdrWriter() : bytes_{0x00, 0x01, 0x00, 0x00} {}

  template <typename T>
  void put(T value) {
    align(sizeof(T));
    std::uint8_t raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));  // the test host is little endian, like the wire
    bytes_.insert(bytes_.end(), raw, raw + sizeof(T));
  }
  void put_string(const std::string& s) {
    put<std::uint32_t>(static_cast<std::uint32_t>(s.size() + 1));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
    bytes_.push_back(0);
  }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  void align(std::size_t n) {
    while ((bytes_.size() - 4) % n != 0) bytes_.push_back(0);
  }
  std::vector<std::uint8_t> bytes_;
};

// One text holding the root types and everything they use, in nested modules.
const char* kIdl = R"(module builtin_interfaces {
  module msg {
    struct Time {
      int32 sec;
      uint32 nanosec;
    };
  };
};
module std_msgs {
  module msg {
    struct Header {
      builtin_interfaces::msg::Time stamp;
      string frame_id;
    };
  };
};
module usv_msgs {
  module msg {
    struct Contact {
      uint64 id;
      double range_m;
      float bearing_rad;
      int8 kind;
      uint8 confidence;
      string label;
    };
    struct ContactList {
      std_msgs::msg::Header header;
      sequence<usv_msgs::msg::Contact> contacts;
      sequence<uint8> raw;
      double heading;
      int8 flags[3];
      uint16 count;
      boolean valid;
    };
  };
};
)";

struct Written {
  std::vector<std::uint8_t> cdr;
  json fields;
};

Written header_message(int i) {
  CdrWriter w;
  json f;
  const std::int32_t sec = 1700000000 + i;
  const std::uint32_t nanosec = 123456789u + static_cast<std::uint32_t>(i);
  const std::string frame = i % 2 == 0 ? "map" : "base_link/ü";  // non-ASCII UTF-8 too
  w.put(sec);
  w.put(nanosec);
  w.put_string(frame);
  f["stamp"] = {{"sec", sec}, {"nanosec", nanosec}};
  f["frame_id"] = frame;
  return {w.bytes(), f};
}

Written contact_list_message(int i) {
  CdrWriter w;
  json f;
  const Written header = header_message(i);
  // Reuse the header's bytes: everything after the encapsulation header.
  for (std::size_t k = 4; k < header.cdr.size(); ++k) {
    const std::uint8_t b = header.cdr[k];
    w.put(b);
  }
  f["header"] = header.fields;

  const std::uint32_t n = static_cast<std::uint32_t>(i % 3 + 1);
  w.put(n);
  json contacts = json::array();
  for (std::uint32_t c = 0; c < n; ++c) {
    const std::uint64_t id = 18446744073709551557ull - static_cast<std::uint64_t>(i * 10 + c);
    const double range = 1234.5678 + i * 0.1 + c;
    const float bearing = -1.25f + 0.5f * static_cast<float>(c);  // exact in binary
    const std::int8_t kind = static_cast<std::int8_t>(-3 + static_cast<int>(c));
    const std::uint8_t confidence = static_cast<std::uint8_t>(200 + c);
    const std::string label = "vessel-" + std::to_string(i) + "-" + std::to_string(c);
    w.put(id);
    w.put(range);
    w.put(bearing);
    w.put(kind);
    w.put(confidence);
    w.put_string(label);
    contacts.push_back({{"id", std::to_string(id)},
                        {"range_m", range},
                        {"bearing_rad", bearing},
                        {"kind", kind},
                        {"confidence", confidence},
                        {"label", label}});
  }
  f["contacts"] = contacts;

  const std::uint32_t raw_n = static_cast<std::uint32_t>(i % 5);
  w.put(raw_n);
  json raw = json::array();
  for (std::uint32_t k = 0; k < raw_n; ++k) {
    const std::uint8_t b = static_cast<std::uint8_t>(250 + k);
    w.put(b);
    raw.push_back(b);
  }
  f["raw"] = raw;

  const double heading = 3.141592653589793 - i;
  w.put(heading);
  f["heading"] = heading;
  json flags = json::array();
  for (int k = 0; k < 3; ++k) {
    const std::int8_t v = static_cast<std::int8_t>(k - 1 - i % 2);
    w.put(v);
    flags.push_back(v);
  }
  f["flags"] = flags;
  const std::uint16_t count = static_cast<std::uint16_t>(60000 + i);
  w.put(count);
  f["count"] = count;
  const bool valid = i % 2 == 1;
  w.put(static_cast<std::uint8_t>(valid));
  f["valid"] = valid;
  return {w.bytes(), f};
}

std::string run(const std::string& command, int& status) {
  std::string output;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) {
    status = -1;
    return "popen failed";
  }
  char buffer[4096];
  while (std::fgets(buffer, sizeof(buffer), pipe) != nullptr) output += buffer;
  status = ::pclose(pipe);
  return output;
}

class NodeReaderTest : public ::testing::TestWithParam<Compression> {};

TEST_P(NodeReaderTest, DecodesEveryFieldWeWroteWithTheOfficialPackages) {
  testing::TempDir dir;
  const std::string path = dir.file("interop.mcap");
  WriterOptions options;
  options.compression = GetParam();
  options.chunk_size = 2048;  // several chunks, so indexes and ordering across chunks matter
  json expected;
  expected["library"] = options.library;
  expected["compression"] = std::string(to_string(GetParam()));
  expected["min_chunks"] = 2;
  {
    McapWriter writer(path, options);
    const std::string list_name = ros_name_to_idl_scoped("usv_msgs/msg/ContactList");
    const std::string header_name = ros_name_to_idl_scoped("std_msgs/msg/Header");
    const std::uint16_t list_schema = writer.add_schema(list_name, "omgidl", std::string(kIdl));
    const std::uint16_t header_schema = writer.add_schema(header_name, "omgidl", std::string(kIdl));

    KeyValueMap list_meta{{kDdsTypeNameKey, "usv_msgs::msg::dds_::ContactList_"},
                          {kRosTypeNameKey, "usv_msgs/msg/ContactList"}};
    write_qos({Durability::kVolatile, Reliability::kBestEffort, History::kKeepLast, 5}, list_meta);
    KeyValueMap header_meta{{kDdsTypeNameKey, "std_msgs::msg::dds_::Header_"},
                            {kRosTypeNameKey, "std_msgs/msg/Header"}};
    write_qos({Durability::kTransientLocal, Reliability::kReliable, History::kKeepLast, 1},
              header_meta);
    const std::uint16_t list_channel =
        writer.add_channel(list_schema, "/usv/contacts", "cdr", list_meta);
    const std::uint16_t header_channel =
        writer.add_channel(header_schema, "/usv/frame", "cdr", header_meta);
    expected["channels"]["/usv/contacts"] = {{"schema_name", list_name}, {"metadata", list_meta}};
    expected["channels"]["/usv/frame"] = {{"schema_name", header_name}, {"metadata", header_meta}};

    json messages = json::array();
    for (int i = 0; i < 60; ++i) {
      const bool is_list = i % 4 != 0;
      const Written m = is_list ? contact_list_message(i) : header_message(i);
      const Timestamp t = 1'700'000'000'000'000'000ull + static_cast<Timestamp>(i) * 100'000'000ull;
      writer.write(is_list ? list_channel : header_channel, t, t, m.cdr.data(), m.cdr.size());
      messages.push_back({{"topic", is_list ? "/usv/contacts" : "/usv/frame"},
                          {"log_time", std::to_string(t)},
                          {"fields", m.fields}});
    }
    expected["messages"] = messages;
    writer.close();
  }
  const std::string expected_path = dir.file("expected.json");
  std::ofstream(expected_path) << expected.dump(1);

  int status = 0;
  const std::string output =
      run(std::string("\"") + USV_NODE_EXECUTABLE + "\" \"" + USV_BAG_JS_DIR +
              "/check_mcap.js\" \"" + path + "\" \"" + expected_path + "\"",
          status);
  std::printf("%s", output.c_str());
  EXPECT_EQ(status, 0) << output;
  EXPECT_NE(output.find("check_mcap: OK"), std::string::npos) << output;
  EXPECT_NE(output.find("ROS-style root name rejected"), std::string::npos) << output;
}

INSTANTIATE_TEST_SUITE_P(EachCompression, NodeReaderTest,
                         ::testing::Values(Compression::kNone, Compression::kLz4,
                                           Compression::kZstd),
                         [](const auto& info) {
                           return info.param == Compression::kNone
                                      ? std::string("none")
                                      : std::string(to_string(info.param));
                         });

}  // namespace
}  // namespace usv::bag
