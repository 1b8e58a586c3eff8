#pragma once
// The one car model every vehicle instance draws: a body with a sloped hood and boot, a glass
// cabin with a painted roof, four wheels, head and brake lights. Built in metres for a reference
// car of kCarReferenceSize (length, width, height) with its origin on the ground at the centre of
// its bounding box; an instance scales it to its own dimensions.
#include <array>
#include <cstddef>

#include "core/render/mesh_data.hpp"

namespace e2e::render {

inline constexpr std::array<float, 3> kCarReferenceSize{4.6f, 1.9f, 1.5f};

// The wheels come last: the first `*distant_indices` indices (when asked for) are the car without
// them, drawn for cars beyond the renderer's detail range, where a wheel is under two pixels.
MeshData build_car_mesh(std::size_t* distant_indices = nullptr);

}  // namespace e2e::render
