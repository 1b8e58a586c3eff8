#pragma once
// CRC-32 (IEEE 802.3, the zip and PNG polynomial): the checksum of checkpoints and zip entries.
#include <cstdint>
#include <string_view>

namespace e2e::nn {

std::uint32_t crc32(std::string_view bytes, std::uint32_t crc = 0);

}  // namespace e2e::nn
