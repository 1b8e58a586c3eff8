#pragma once
// GLSL 3.30 sources of the renderer's programs. All of them read two uniform blocks: Frame
// (weather, shadow matrix, traffic-light states; binding kFrameBlock) and Camera (the view of the
// pass; binding kCameraBlock). Kept cheap for llvmpipe: one shadow tap, lighting per vertex.
#include <string>

namespace e2e::render {

inline constexpr unsigned kFrameBlock = 0;
inline constexpr unsigned kCameraBlock = 1;
inline constexpr int kShadowUnit = 0;
inline constexpr int kAtlasUnit = 1;
inline constexpr int kNoiseUnit = 2;
// Traffic-light states travel as bytes, four per uint, in a uvec4 array of this many entries.
inline constexpr int kLightWords = 256;
inline constexpr int kMaxLights = kLightWords * 16;

// One fragment shader, specialised per kind of geometry: on a software rasteriser every branch
// of a shader costs every pixel, so each program carries only the looks its surfaces need.
enum class SceneProgram {
  kStructures,  // static solids: facades with windows, roofs, posts, lamps
  kGround,      // static flat layers: paint, roads, the ground
  kWetGround,   // the same with wet darkening and sky reflections
  kSidewalks,   // sidewalks, with their slab joints
  kWetSidewalks,
  kVehicles,  // the car model, one instance per vehicle, glossy paint and glass
  kSigns,     // sign faces, textured from the atlas
};

std::string scene_vertex_source(SceneProgram program);
std::string scene_fragment_source(SceneProgram program);
// Depth only, for the town's shadow map (static solids).
std::string depth_vertex_source();
std::string depth_fragment_source();
// Vehicles' shadow polygons, blended multiplicatively (vehicle_shadows.hpp).
std::string vehicle_shadow_vertex_source();
std::string vehicle_shadow_fragment_source();
// A grid over the viewport behind everything, kSkyColumns x kSkyRows quads of 6 vertices from the
// bottom row up, no attributes: rows [r, kSkyRows) are vertices [r * kSkyRowVertices,
// kSkyVertices).
inline constexpr int kSkyColumns = 16, kSkyRows = 10;
inline constexpr int kSkyRowVertices = kSkyColumns * 6;
inline constexpr int kSkyVertices = kSkyRows * kSkyRowVertices;
std::string sky_vertex_source();
std::string sky_fragment_source();

}  // namespace e2e::render
