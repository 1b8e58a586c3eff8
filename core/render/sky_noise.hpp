#pragma once
// A small tiling value-noise image for the clouds of the sky shader; a texture lookup is far
// cheaper on a software rasteriser than evaluating noise per pixel.
#include <cstdint>
#include <vector>

namespace e2e::render {

inline constexpr int kSkyNoiseSize = 128;

// kSkyNoiseSize^2 bytes, the same on every run.
std::vector<std::uint8_t> make_sky_noise();

}  // namespace e2e::render
