#pragma once

// Hand-built (possibly corrupt) safetensors files for the model-file tests.

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "usv/nn/safetensors.hpp"
#include "support/temp_dir.hpp"

namespace usv::nn::test {

using TempDir = usv::testing::TempDir;

inline std::string float_bytes(std::initializer_list<float> values) {
  std::string bytes;
  for (float v : values) bytes.append(reinterpret_cast<const char*>(&v), sizeof(float));
  return bytes;
}

// Writes <8-byte little-endian length><header><data>; length defaults to header.size().
inline void write_raw(const std::string& path, const std::string& header, const std::string& data,
                      std::int64_t length = -1) {
  const std::uint64_t n = length < 0 ? header.size() : static_cast<std::uint64_t>(length);
  std::ofstream out(path, std::ios::binary);
  for (int i = 0; i < 8; ++i) out.put(static_cast<char>((n >> (8 * i)) & 0xff));
  out << header << data;
}

inline const char* kGoodMetadata =
    R"("__metadata__": {"format": "usv-planning-model", "format_version": "1"})";

// Expects load_safetensors(path) to throw a ModelFileError naming the file and
// containing fragment.
inline void expect_load_error(const std::string& path, const std::string& fragment) {
  try {
    load_safetensors(path);
    ADD_FAILURE() << "loaded " << path << " without error";
  } catch (const ModelFileError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find(fragment), std::string::npos)
        << "expected \"" << fragment << "\" in: " << message;
    EXPECT_EQ(error.path(), path);
  }
}

}  // namespace usv::nn::test
