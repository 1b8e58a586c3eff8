#pragma once
// Street trees: a render-only decoration of the verges between sidewalks and buildings. They stand
// off every lane (never where a vehicle drives, so the physics, which does not know them, and the
// pictures agree wherever a car can be), clear of buildings, posts and junctions, at spacings drawn
// from the scene's seed, so the same town and seed always grow the same trees.
#include <vector>

#include "core/map/road_network.hpp"
#include "core/world/static_scene.hpp"

namespace e2e::render {

struct Tree {
  double x = 0, y = 0;
  double trunk_height = 0, crown_radius = 0, crown_height = 0;
  int shade = 0;  // which of a few greens
};

std::vector<Tree> place_trees(const map::RoadNetwork& network, const world::StaticScene& scene);

}  // namespace e2e::render
