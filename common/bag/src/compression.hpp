#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "usv/bag/mcap_types.hpp"

namespace usv::bag::detail {

// Appends the compressed form of `data` to `out` (zstd frame, LZ4 frame, or a copy).
void compress(Compression compression, int level, const std::uint8_t* data, std::size_t size,
              std::vector<std::uint8_t>& out);

// Decompresses exactly `uncompressed_size` bytes. Throws McapError (kUnknownCompression,
// kDecompression) naming `file` and `offset` (the chunk's records field).
std::vector<std::uint8_t> decompress(const std::string& compression, const std::uint8_t* data,
                                     std::size_t size, std::uint64_t uncompressed_size,
                                     const std::string& file, std::uint64_t offset);

}  // namespace usv::bag::detail
