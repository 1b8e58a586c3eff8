#pragma once
// Speed-limit sign faces drawn once into one texture: a white disc with a red ring and the limit
// in black, one square cell per distinct limit, so that every sign of the town is one textured
// disc and the numbers stay legible at the distance a driver reads them.
#include <array>
#include <cstdint>
#include <map>
#include <vector>

#include "core/world/static_scene.hpp"

namespace e2e::render {

struct SignAtlas {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // rows top first
  // Per limit (km/h, rounded): the cell's centre and half size in texture coordinates (v down).
  std::map<int, std::array<float, 4>> cells;
};

// One cell per distinct rounded limit in `kmh`; an atlas of one blank cell when there are none.
SignAtlas build_sign_atlas(const std::vector<double>& kmh);

}  // namespace e2e::render
