#include "core/data/png_encoder.hpp"

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include <libdeflate.h>

#include "core/base/checksum.hpp"
#include "core/base/error.hpp"

namespace e2e::data {
namespace {

// One compressor per thread and level, made on first use (libdeflate's are not thread-safe and
// cost some 100 KB to set up).
libdeflate_compressor& compressor(int level) {
  struct Owned {
    std::array<libdeflate_compressor*, 10> by_level{};
    ~Owned() {
      for (libdeflate_compressor* c : by_level)
        if (c) libdeflate_free_compressor(c);
    }
  };
  thread_local Owned owned;
  libdeflate_compressor*& c = owned.by_level[static_cast<std::size_t>(level)];
  if (c == nullptr) c = libdeflate_alloc_compressor(level);
  if (c == nullptr) fail(ErrorCode::kOutOfMemory, "png: cannot make a deflate compressor");
  return *c;
}

void put_be32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

// Length, type, data, CRC of type and data. The data is already at out[data_at...].
void close_chunk(std::vector<std::uint8_t>& out, std::size_t type_at) {
  const std::size_t length = out.size() - type_at - 4;
  for (int k = 0; k < 4; ++k)
    out[type_at - 4 + static_cast<std::size_t>(k)] =
        static_cast<std::uint8_t>(length >> (24 - 8 * k));
  put_be32(out, crc32(std::span<const std::uint8_t>(out.data() + type_at, length + 4)));
}

std::size_t open_chunk(std::vector<std::uint8_t>& out, const char* type) {
  put_be32(out, 0);  // the length, filled in by close_chunk
  const std::size_t type_at = out.size();
  out.insert(out.end(), type, type + 4);
  return type_at;
}

}  // namespace

void encode_png_rgb(std::span<const std::uint8_t> rgb, int width, int height,
                    std::vector<std::uint8_t>& out, int level) {
  require(width >= 1 && height >= 1, "png: width and height must be positive");
  require(level >= 0 && level <= 9,
          "png: the compression level must be 0..9, got " + std::to_string(level));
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
  libdeflate_compressor& c = compressor(level);
  const std::size_t data_at = out.size();
  out.resize(data_at + libdeflate_zlib_compress_bound(&c, rows.size()));
  const std::size_t packed = libdeflate_zlib_compress(&c, rows.data(), rows.size(),
                                                      out.data() + data_at, out.size() - data_at);
  if (packed == 0) fail(ErrorCode::kInternal, "png: the compressed rows exceed their bound");
  out.resize(data_at + packed);
  close_chunk(out, at);
  at = open_chunk(out, "IEND");
  close_chunk(out, at);
}

void write_png_rgb(const std::string& path, std::span<const std::uint8_t> rgb, int width,
                   int height, int level) {
  thread_local std::vector<std::uint8_t> file;  // one buffer per writer thread, reused
  file.clear();
  encode_png_rgb(rgb, width, height, file, level);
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
