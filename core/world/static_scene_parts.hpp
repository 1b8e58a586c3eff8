#pragma once
// The builders of StaticScene, one file per part, run in this order by build_static_scene.
#include "core/base/seeded_random.hpp"
#include "core/map/road_network.hpp"
#include "core/world/static_scene.hpp"

namespace e2e::world {

// Road, junction and sidewalk surfaces from the lanes (scene_surfaces.cpp).
void add_lane_surfaces(const map::RoadNetwork& network, StaticScene& scene);
// Traffic-light posts and heads, speed-sign posts and plates, lamp poles (street_furniture.cpp).
void add_street_furniture(const map::RoadNetwork& network, const StaticSceneOptions& options,
                          StaticScene& scene);
// Buildings behind the outermost lanes of every road (building_placement.cpp).
void add_buildings(const map::RoadNetwork& network, SeededRandom& random, StaticScene& scene);

// True when a point lies on a lane of `set`, or closer than `clearance` to one's border.
bool near_lane(const map::RoadNetwork& network, double x, double y, double clearance,
               map::LaneSet set);
// The height of the surface at a point: kSidewalkHeightM on a sidewalk lane, else 0.
double surface_z(const map::RoadNetwork& network, double x, double y);

}  // namespace e2e::world
