#pragma once
// Everything a town needs that does not change between episodes, built once and shared: the road
// network, its static scene and collision shapes, junction conflicts, per-lane facts and the
// indexed lane marks and curbs.
#include <cstdint>
#include <memory>
#include <string>

#include "core/map/road_network.hpp"
#include "core/world/infraction_monitor.hpp"
#include "core/world/junction_conflicts.hpp"
#include "core/world/lane_table.hpp"
#include "core/world/static_colliders.hpp"
#include "core/world/static_scene.hpp"

namespace e2e::world {

struct TownAssets {
  TownAssets(map::RoadNetwork network, std::string name, std::uint64_t scene_seed);

  std::string name;
  std::uint64_t scene_seed;
  map::RoadNetwork network;
  StaticScene scene;
  std::shared_ptr<const StaticColliders> colliders;
  JunctionConflicts conflicts;
  LaneTable lanes;
  RoadLines lines;
};

}  // namespace e2e::world
