// The checksums are the standard ones (the check values of CRC-32/ISO-HDLC and Adler-32), continue
// across pieces, and agree with the plain definition over long inputs.
#include "core/base/checksum.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace e2e {
namespace {

TEST(Checksum, Crc32IsTheZipAndPngCrc) {
  const std::string digits = "123456789";
  EXPECT_EQ(crc32(digits), 0xCBF43926u);
  EXPECT_EQ(crc32(std::string_view(digits).substr(4), crc32(std::string_view(digits).substr(0, 4))),
            0xCBF43926u);  // continued
  EXPECT_EQ(crc32(std::string_view()), 0u);
  const std::vector<std::uint8_t> bytes(digits.begin(), digits.end());
  EXPECT_EQ(crc32(std::span<const std::uint8_t>(bytes)), 0xCBF43926u);
  // Against the bitwise definition over a long, uneven input.
  std::vector<std::uint8_t> data(100003);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<std::uint8_t>(i * 131 + 7);
  std::uint32_t c = ~0u;
  for (std::uint8_t v : data) {
    c ^= v;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
  }
  EXPECT_EQ(crc32(std::span<const std::uint8_t>(data)), ~c);
}

TEST(Checksum, Adler32IsZlibs) {
  const std::string wiki = "Wikipedia";
  const std::vector<std::uint8_t> w(wiki.begin(), wiki.end());
  EXPECT_EQ(adler32(w), 0x11E60398u);
  EXPECT_EQ(adler32(std::span<const std::uint8_t>()), 1u);
  // Longer than one 5552-byte stretch: against the plain sum, and continued across pieces.
  std::vector<std::uint8_t> data(20011);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<std::uint8_t>(i * 7 + 3);
  std::uint32_t a = 1, b = 0;
  for (std::uint8_t v : data) {
    a = (a + v) % 65521;
    b = (b + a) % 65521;
  }
  EXPECT_EQ(adler32(data), (b << 16) | a);
  const std::span<const std::uint8_t> all(data);
  EXPECT_EQ(adler32(all.subspan(7000), adler32(all.first(7000))), (b << 16) | a);
}

}  // namespace
}  // namespace e2e
