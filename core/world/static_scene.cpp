#include "core/world/static_scene.hpp"

#include <cmath>

#include "core/world/static_scene_parts.hpp"

namespace e2e::world {

namespace {

// Far enough that the horizon shows ground, not void, from any street.
constexpr double kGroundMarginM = 200.0;

}  // namespace

bool near_lane(const map::RoadNetwork& network, double x, double y, double clearance,
               map::LaneSet set) {
  const map::Location loc = network.locate(x, y, set);
  if (loc.lane == map::kNoLane) return false;
  if (loc.on_lane) return true;
  return std::abs(loc.offset) - 0.5 * loc.width < clearance;
}

double surface_z(const map::RoadNetwork& network, double x, double y) {
  const map::Location loc = network.locate(x, y, map::LaneSet::kAll);
  if (loc.lane == map::kNoLane || !loc.on_lane) return 0.0;
  return network.lane(loc.lane).type == map::odr::LaneType::kSidewalk ? kSidewalkHeightM : 0.0;
}

StaticScene build_static_scene(const map::RoadNetwork& network, std::uint64_t seed,
                               const StaticSceneOptions& options) {
  StaticScene scene;
  scene.seed = seed;
  const map::Bounds& b = network.stats().bounds;
  scene.ground = {b.min_x - kGroundMarginM, b.min_y - kGroundMarginM, b.max_x + kGroundMarginM,
                  b.max_y + kGroundMarginM};
  add_lane_surfaces(network, scene);
  add_street_furniture(network, options, scene);
  if (options.buildings) {
    SeededRandom random(seed ^ 0x5EED0B11D1E5ull);
    add_buildings(network, random, scene);
  }
  return scene;
}

}  // namespace e2e::world
