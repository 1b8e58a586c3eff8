#pragma once
// The builders of the static scene's meshes, one file per part, called by build_scene_meshes.
#include "core/map/road_network.hpp"
#include "core/render/mesh_shapes.hpp"
#include "core/render/tiled_mesh.hpp"
#include "core/world/static_scene.hpp"

namespace e2e::render {

// Heights above the road plane that keep coplanar layers apart in the depth buffer.
inline constexpr float kGroundZ = -0.03f;  // earth around the streets
inline constexpr float kPaintZ = 0.012f;   // lane marks and stop lines

Rgb8 to_rgb8(const world::Rgb& c);

// The ground plane, road and sidewalk surfaces with curbs, and junction surfaces
// (surface_mesh_builder.cpp).
void add_surfaces(const map::RoadNetwork& network, const world::StaticScene& scene,
                  TiledMeshBuilder& out);
// Lane marks as the map gives them and stop lines at the lights (lane_mark_mesh_builder.cpp).
void add_lane_marks(const map::RoadNetwork& network, TiledMeshBuilder& out);
// Buildings with facades, posts, poles with lamp arms, light housings with their lamps, sign
// plates and street trees (structure_mesh_builder.cpp).
void add_structures(const map::RoadNetwork& network, const world::StaticScene& scene,
                    TiledMeshBuilder& out);

}  // namespace e2e::render
