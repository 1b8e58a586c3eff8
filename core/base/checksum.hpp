#pragma once
// The two checksums of the formats the project writes, from libdeflate (the same functions as
// zlib's, faster): CRC-32 (IEEE 802.3: zip entries, PNG chunks, checkpoints, file identities) and
// Adler-32 (zlib streams). Each continues from the value given (a fresh start by default).
#include <cstdint>
#include <span>
#include <string_view>

namespace e2e {

std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc = 0);
std::uint32_t crc32(std::string_view bytes, std::uint32_t crc = 0);
std::uint32_t adler32(std::span<const std::uint8_t> bytes, std::uint32_t adler = 1);

}  // namespace e2e
