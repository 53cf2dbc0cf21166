#include "crc32.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <vector>

namespace usv::bag::detail {
namespace {

// The CRC-32 check value of the IEEE polynomial (the catalogue's "CRC-32/ISO-HDLC"), which
// MCAP's CRC fields use.
TEST(Crc32, GivesTheCatalogueCheckValueFor123456789) {
  const char* text = "123456789";
  EXPECT_EQ(crc32(reinterpret_cast<const std::uint8_t*>(text), std::strlen(text)), 0xCBF43926u);
  EXPECT_EQ(crc32(nullptr, 0), 0u);
}

// The writer and the reader feed the data section in pieces of any size: the running state
// must give the same CRC however the bytes are split.
TEST(Crc32, GivesTheSameValueHoweverTheBytesAreSplitAcrossUpdates) {
  std::vector<std::uint8_t> bytes(10007);
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<std::uint8_t>(i * 131 + 7);
  const std::uint32_t whole = crc32(bytes.data(), bytes.size());
  for (std::size_t piece : {1u, 3u, 8u, 1000u, 4096u}) {
    std::uint32_t state = kCrc32Init;
    for (std::size_t at = 0; at < bytes.size(); at += piece) {
      state = crc32_update(state, bytes.data() + at, std::min(piece, bytes.size() - at));
    }
    EXPECT_EQ(crc32_final(state), whole) << "pieces of " << piece << " bytes";
  }
}

}  // namespace
}  // namespace usv::bag::detail
