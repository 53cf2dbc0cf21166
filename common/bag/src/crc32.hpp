#pragma once

#include <cstddef>
#include <cstdint>

// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320) as MCAP uses it. Computed by zlib,
// whose braided implementation is faster than a slice-by-8 table of our own (the figures
// are in common/bag/README.md): the recorder checksums every byte twice (chunk and data
// section), so at chart-sized messages the CRC is a visible share of its CPU time.
namespace usv::bag::detail {

inline constexpr std::uint32_t kCrc32Init = 0xFFFFFFFFu;

std::uint32_t crc32_update(std::uint32_t state, const std::uint8_t* data, std::size_t size);
inline std::uint32_t crc32_final(std::uint32_t state) { return state ^ 0xFFFFFFFFu; }
inline std::uint32_t crc32(const std::uint8_t* data, std::size_t size) {
  return crc32_final(crc32_update(kCrc32Init, data, size));
}

}  // namespace usv::bag::detail
