#include "crc32.hpp"

#include <zlib.h>

namespace usv::bag::detail {

std::uint32_t crc32_update(std::uint32_t state, const std::uint8_t* data, std::size_t size) {
  if (size == 0) return state;
  // zlib takes and returns the finished (inverted) CRC; our running state is the raw register.
  // crc32_z (zlib >= 1.2.9) takes a z_size_t, as wide as size_t.
  const uLong crc = ::crc32_z(crc32_final(state), data, size);
  return crc32_final(static_cast<std::uint32_t>(crc));
}

}  // namespace usv::bag::detail
