#include "crc32.hpp"

#include <zlib.h>

#include <algorithm>
#include <limits>

namespace usv::bag::detail {

std::uint32_t crc32_update(std::uint32_t state, const std::uint8_t* data, std::size_t size) {
  // zlib takes and returns the finished (inverted) CRC; our running state is the raw register.
  uLong crc = crc32_final(state);
  // crc32_z takes a z_size_t, but stay within uInt-sized steps for zlib builds where it is
  // 32-bit.
  constexpr std::size_t kStep = std::numeric_limits<uInt>::max();
  while (size > 0) {
    const std::size_t n = std::min(size, kStep);
    crc = ::crc32_z(crc, data, n);
    data += n;
    size -= n;
  }
  return crc32_final(static_cast<std::uint32_t>(crc));
}

}  // namespace usv::bag::detail
