#include "core/data/png_encoder.hpp"

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/base/error.hpp"
#include "core/data/deflate_encoder.hpp"

namespace e2e::data {
namespace {

// Slicing by 8: entry[k][b] is the CRC of byte b followed by k zero bytes.
struct CrcTable {
  std::array<std::array<std::uint32_t, 256>, 8> entry{};
  CrcTable() {
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      entry[0][n] = c;
    }
    for (std::uint32_t n = 0; n < 256; ++n)
      for (std::size_t k = 1; k < 8; ++k)
        entry[k][n] = entry[0][entry[k - 1][n] & 0xFF] ^ (entry[k - 1][n] >> 8);
  }
};
const CrcTable kCrc;

void put_be32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

// Length, type, data, CRC of type and data. The data is already at out[data_at...].
void close_chunk(std::vector<std::uint8_t>& out, std::size_t type_at) {
  const std::size_t length = out.size() - type_at - 4;
  for (int k = 0; k < 4; ++k)
    out[type_at - 4 + static_cast<std::size_t>(k)] =
        static_cast<std::uint8_t>(length >> (24 - 8 * k));
  put_be32(out, crc32(0, out.data() + type_at, length + 4));
}

std::size_t open_chunk(std::vector<std::uint8_t>& out, const char* type) {
  put_be32(out, 0);  // the length, filled in by close_chunk
  const std::size_t type_at = out.size();
  out.insert(out.end(), type, type + 4);
  return type_at;
}

}  // namespace

std::uint32_t crc32(std::uint32_t crc, const std::uint8_t* data, std::size_t size) {
  const auto& t = kCrc.entry;
  crc = ~crc;
  for (; size >= 8; size -= 8, data += 8) {
    std::uint32_t lo = 0, hi = 0;
    std::memcpy(&lo, data, 4);  // little-endian, as every target of this project
    std::memcpy(&hi, data + 4, 4);
    lo ^= crc;
    crc = t[7][lo & 0xFF] ^ t[6][(lo >> 8) & 0xFF] ^ t[5][(lo >> 16) & 0xFF] ^ t[4][lo >> 24] ^
          t[3][hi & 0xFF] ^ t[2][(hi >> 8) & 0xFF] ^ t[1][(hi >> 16) & 0xFF] ^ t[0][hi >> 24];
  }
  for (; size > 0; --size) crc = t[0][(crc ^ *data++) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

void encode_png_rgb(std::span<const std::uint8_t> rgb, int width, int height,
                    std::vector<std::uint8_t>& out) {
  require(width >= 1 && height >= 1, "png: width and height must be positive");
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  require(rgb.size() == row * static_cast<std::size_t>(height),
          "png: the RGB buffer does not hold width x height x 3 bytes");
  static constexpr std::array<std::uint8_t, 8> kSignature = {0x89, 'P',  'N',  'G',
                                                             '\r', '\n', 0x1A, '\n'};
  out.insert(out.end(), kSignature.begin(), kSignature.end());
  std::size_t at = open_chunk(out, "IHDR");
  put_be32(out, static_cast<std::uint32_t>(width));
  put_be32(out, static_cast<std::uint32_t>(height));
  for (std::uint8_t v : {8, 2, 0, 0, 0}) out.push_back(v);  // 8 bits, RGB, deflate, filter, none
  close_chunk(out, at);

  // Each row behind its filter-type byte (0: none); one buffer per thread, reused.
  thread_local std::vector<std::uint8_t> rows;
  rows.resize((row + 1) * static_cast<std::size_t>(height));
  for (std::size_t y = 0; y < static_cast<std::size_t>(height); ++y) {
    rows[y * (row + 1)] = 0;
    std::memcpy(rows.data() + y * (row + 1) + 1, rgb.data() + y * row, row);
  }
  at = open_chunk(out, "IDAT");
  deflate_rows(rows.data(), rows.size(), 3, row + 1, out);
  close_chunk(out, at);
  at = open_chunk(out, "IEND");
  close_chunk(out, at);
}

void write_png_rgb(const std::string& path, std::span<const std::uint8_t> rgb, int width,
                   int height) {
  thread_local std::vector<std::uint8_t> file;  // one buffer per writer thread, reused
  file.clear();
  encode_png_rgb(rgb, width, height, file);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) fail(ErrorCode::kIo, path + ": cannot write the PNG: " + std::strerror(errno));
  const bool written = std::fwrite(file.data(), 1, file.size(), f) == file.size();
  const int err = errno;
  if (std::fclose(f) != 0 || !written) {
    std::remove(path.c_str());
    fail(ErrorCode::kIo, path + ": cannot write the PNG: " + std::strerror(written ? errno : err));
  }
}

}  // namespace e2e::data
