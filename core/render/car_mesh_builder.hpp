#pragma once
// The one car model every vehicle instance draws: a body with a sloped hood and boot, a glass
// cabin with a painted roof, four wheels, head and brake lights. Built in metres for a reference
// car of kCarReferenceSize (length, width, height) with its origin on the ground at the centre of
// its bounding box; an instance scales it to its own dimensions.
#include <array>

#include "core/render/mesh_data.hpp"

namespace e2e::render {

inline constexpr std::array<float, 3> kCarReferenceSize{4.6f, 1.9f, 1.5f};

MeshData build_car_mesh();

}  // namespace e2e::render
