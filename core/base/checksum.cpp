#include "core/base/checksum.hpp"

#include <libdeflate.h>

namespace e2e {

std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc) {
  return libdeflate_crc32(crc, bytes.data(), bytes.size());
}

std::uint32_t crc32(std::string_view bytes, std::uint32_t crc) {
  return libdeflate_crc32(crc, bytes.data(), bytes.size());
}

std::uint32_t adler32(std::span<const std::uint8_t> bytes, std::uint32_t adler) {
  return libdeflate_adler32(adler, bytes.data(), bytes.size());
}

}  // namespace e2e
