#pragma once
// PNG files of the recorder's RGB camera frames: 8-bit RGB, no interlace, filter type 0 on every
// row (rendered frames compress best unfiltered at the fast levels: flat sky, road and walls
// repeat one pixel back and one row up, which deflate's matches find without a filter), one IDAT
// chunk compressed by libdeflate. Lossless; any PNG reader decodes it (tests decode with OpenCV's
// libpng).
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace e2e::data {

// The campaigns' level: libdeflate's fastest, files a little smaller than zlib's level 1.
inline constexpr int kDefaultPngLevel = 1;

// The PNG file of an RGB image (height rows of width x 3 bytes) at compression `level` (0: stored,
// 1 fastest .. 9 smallest), appended to `out`. kInvalidArg for a bad size or level.
void encode_png_rgb(std::span<const std::uint8_t> rgb, int width, int height,
                    std::vector<std::uint8_t>& out, int level = kDefaultPngLevel);

// Writes it to `path`; Error(kIo) naming the file when it cannot be written whole (nothing of it
// is left then).
void write_png_rgb(const std::string& path, std::span<const std::uint8_t> rgb, int width,
                   int height, int level = kDefaultPngLevel);

}  // namespace e2e::data
