#pragma once
// PNG files of the recorder's RGB camera frames, written without libpng: 8-bit RGB, no
// interlace, filter type 0 on every row (rendered frames compress best unfiltered when matches
// look one pixel back and one row up), one IDAT chunk from deflate_rows(). Lossless; any PNG
// reader decodes it (tests decode with OpenCV's libpng).
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace e2e::data {

// The PNG file of an RGB image (height rows of width x 3 bytes), appended to `out`.
void encode_png_rgb(std::span<const std::uint8_t> rgb, int width, int height,
                    std::vector<std::uint8_t>& out);

// Writes it to `path`; Error(kIo) naming the file when it cannot be written whole.
void write_png_rgb(const std::string& path, std::span<const std::uint8_t> rgb, int width,
                   int height);

// CRC-32 (ISO 3309, as PNG chunks carry it) of data, continuing from `crc` (0 to start).
std::uint32_t crc32(std::uint32_t crc, const std::uint8_t* data, std::size_t size);

}  // namespace e2e::data
