#pragma once
// The static scene of a town: everything that never moves, as one description that both the Bullet
// world (collision shapes) and the renderer (meshes) consume, so that what a camera sees is what
// the car hits. It is built once per (road network, scene seed) and is immutable afterwards.
//
// Frame: the map's inertial frame (OpenDRIVE x east, y north), z up, metres. The ground is the
// plane z = 0; road surfaces lie on it; sidewalks are raised by kSidewalkHeightM, so their
// road-side wall is the curb. On a network with relief (RoadNetwork::has_relief) lane surfaces
// follow the road's height (Extrusion::outline_z), and where a road is above kDeckMinHeightM it
// stands on a bridge deck (a slab under the road, SceneKind::kBridgeDeck).
//
// Primitives (all solids):
// - Extrusion: a polygon outline in the x-y plane, extruded from z = base_z to base_z + height.
//   The top face is given as triangles (indices into the outline), so consumers never triangulate
//   a non-convex outline themselves; side walls are the outline's edges. Road surfaces are
//   extrusions of height 0 (a flat face on the ground, no collision shape).
// - Box: an oriented box (yaw about z).
// - Cylinder: a vertical cylinder standing on base_z.
// Every primitive carries a SceneKind (what it is: the physics classifies collisions by it) and a
// Material plus an sRGB colour (how it looks; buildings vary their colour by seed).
//
// Lane marks are not repeated here: the renderer paints RoadNetwork::marks() on the road surface.
// Dynamic parts (the lamp colours of traffic lights, vehicles) come per frame in WorldSnapshot; the
// LightHead and SignFace references say where they are.
#include <array>
#include <cstdint>
#include <vector>

#include "core/map/road_network.hpp"

namespace e2e::world {

inline constexpr double kSidewalkHeightM = 0.15;
// A road surface this far above the ground gets a deck under it, kDeckThicknessM thick.
inline constexpr double kDeckMinHeightM = 0.5;
inline constexpr double kDeckThicknessM = 0.8;

enum class SceneKind : std::uint8_t {
  kRoad,              // a drivable lane's surface (flat, visual only)
  kJunction,          // a junction's surface (flat, visual only)
  kSidewalk,          // a raised sidewalk lane; its road-side wall is the curb
  kBuilding,          // placed along the roads from the seed
  kPole,              // street lamp poles along the sidewalks
  kTrafficLightPost,  // the post of a traffic light
  kTrafficLightHead,  // the housing of a traffic light's lamps
  kSignPost,          // the post of a speed sign
  kSignPlate,         // the plate of a speed sign
  kBridgeDeck,        // the slab under a raised road (relief networks only; visual only)
};

enum class Material : std::uint8_t {
  kAsphalt,
  kConcrete,  // sidewalks
  kBrick,
  kPlaster,
  kGlass,
  kMetal,  // poles, posts, light housings
  kSignFace,
};

using Rgb = std::array<std::uint8_t, 3>;

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

struct Extrusion {
  SceneKind kind = SceneKind::kBuilding;
  Material material = Material::kConcrete;
  Rgb color{128, 128, 128};
  std::vector<map::Point2> outline;                     // counter-clockwise, not closed
  std::vector<std::array<std::uint32_t, 3>> triangles;  // of the top face, counter-clockwise
  double base_z = 0, height = 0;
  // On a network with relief, the lane surfaces follow the road: each outline point's base lies
  // at base_z + outline_z[i] (the top at that plus height). Empty: flat at base_z.
  std::vector<double> outline_z;
  map::LaneId lane = map::kNoLane;  // the lane it is the surface of (roads, sidewalks)
  int junction = -1;                // the junction it is the surface of (kJunction)
};

struct Box {
  SceneKind kind = SceneKind::kSignPlate;
  Material material = Material::kMetal;
  Rgb color{128, 128, 128};
  Vec3 center;
  double yaw = 0;  // of the box's x axis from the world's x axis
  double half_x = 0, half_y = 0, half_z = 0;
};

struct Cylinder {
  SceneKind kind = SceneKind::kPole;
  Material material = Material::kMetal;
  Rgb color{128, 128, 128};
  map::Point2 base;
  double base_z = 0, radius = 0, height = 0;
};

// Where a traffic light's lamps are: the renderer colours them from WorldSnapshot::lights[light].
struct LightHead {
  int light = -1;     // index into RoadNetwork::traffic_lights()
  int post = -1;      // index into StaticScene::cylinders
  int housing = -1;   // index into StaticScene::boxes
  Vec3 lamp;          // centre of the lamp column, on the face that looks at the traffic
  double facing = 0;  // heading the lamps face (against the incoming traffic's heading)
};

// A speed sign's plate; the renderer writes `kmh` on it.
struct SignFace {
  int sign = -1;   // index into RoadNetwork::speed_signs()
  int post = -1;   // index into StaticScene::cylinders
  int plate = -1;  // index into StaticScene::boxes
  double kmh = 0;
  double facing = 0;
};

struct StaticScene {
  map::Bounds ground;  // extent of the ground plane z = 0 (the network's bounds plus a margin)
  std::vector<Extrusion> extrusions;
  std::vector<Box> boxes;
  std::vector<Cylinder> cylinders;
  std::vector<LightHead> light_heads;
  std::vector<SignFace> sign_faces;
  std::uint64_t seed = 0;
};

struct StaticSceneOptions {
  bool buildings = true;
  bool street_lamps = true;
  double lamp_spacing_m = 35.0;
};

// The scene of a network: road and junction surfaces, raised sidewalks from the sidewalk lanes,
// buildings along the roads (never on a lane or a junction; the layout depends only on the network
// and the seed), lamp poles, traffic-light posts with their heads and speed-sign posts with plates.
StaticScene build_static_scene(const map::RoadNetwork& network, std::uint64_t seed,
                               const StaticSceneOptions& options = {});

}  // namespace e2e::world
