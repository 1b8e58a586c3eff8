#pragma once
// Vehicles' sun shadows as polygons on the ground. The town's shadow map is drawn once per sun
// direction (shadow_map.hpp), so what moves casts its shadow another way: each car's body and
// cabin corners are projected along the sun onto the plane it stands on, and their convex hull is
// drawn over the road in the cameras' pass, darkening what is lit there as the shadow map would.
// One convex polygon per car, so no pixel of one car's shadow is darkened twice.
#include <array>
#include <vector>

#include "core/world/world_snapshot.hpp"

namespace e2e::render {

// Shadows longer than this many times the car's height are cut there (a sun at the horizon).
inline constexpr double kMaxShadowLengthRatio = 8.0;

// Appends the triangles (x, y, z per vertex, counter-clockwise seen from above) of the shadow of
// every vehicle but `skip_id` (-1: none) for a sun towards `sun_direction`; nothing when the sun
// is at or below the horizon.
void append_vehicle_shadows(const std::vector<world::VehicleSnapshot>& vehicles, int skip_id,
                            const std::array<float, 3>& sun_direction, std::vector<float>& xyz);

}  // namespace e2e::render
