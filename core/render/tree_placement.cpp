#include "core/render/tree_placement.hpp"

#include <algorithm>
#include <cmath>

#include "core/base/seeded_random.hpp"

namespace e2e::render {

namespace {

constexpr double kPostClearanceM = 2.5;
constexpr double kTreeClearanceM = 6.0;

double distance_to_segment(double px, double py, const map::Point2& a, const map::Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((px - a.x) * dx + (py - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(px - (a.x + t * dx), py - (a.y + t * dy));
}

// Within `clearance` of a building footprint, or inside it.
bool near_building(const world::StaticScene& scene, double x, double y, double clearance) {
  for (const world::Extrusion& e : scene.extrusions) {
    if (e.kind != world::SceneKind::kBuilding || e.outline.size() < 3) continue;
    bool inside = false;
    const std::size_t n = e.outline.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
      const map::Point2& a = e.outline[i];
      const map::Point2& b = e.outline[j];
      if (distance_to_segment(x, y, a, b) < clearance) return true;
      if ((a.y > y) != (b.y > y) && x < (b.x - a.x) * (y - a.y) / (b.y - a.y) + a.x) {
        inside = !inside;
      }
    }
    if (inside) return true;
  }
  return false;
}

bool near_lane(const map::RoadNetwork& network, double x, double y, double clearance) {
  const map::Location loc = network.locate(x, y, map::LaneSet::kAll);
  if (loc.lane == map::kNoLane) return false;
  return loc.on_lane || std::abs(loc.offset) - 0.5 * loc.width < clearance;
}

bool near_posts(const world::StaticScene& scene, double x, double y) {
  return std::any_of(scene.cylinders.begin(), scene.cylinders.end(), [&](const auto& c) {
    return std::hypot(c.base.x - x, c.base.y - y) < kPostClearanceM;
  });
}

}  // namespace

std::vector<Tree> place_trees(const map::RoadNetwork& network, const world::StaticScene& scene) {
  std::vector<Tree> trees;
  for (const map::Lane& lane : network.lanes()) {
    if (lane.type != map::odr::LaneType::kSidewalk || lane.junction >= 0 || lane.length < 8) {
      continue;
    }
    SeededRandom random(scene.seed ^ (0x7BEE5ull * (static_cast<std::uint64_t>(lane.id) + 1)));
    for (double d = random.uniform(3.0, 9.0); d < lane.length - 2.0;
         d += random.uniform(9.0, 16.0)) {
      const map::LanePoint lp = network.lane_point(lane.id, d);
      // A sidewalk's right border (in its direction) is its outer edge; the verge lies beyond.
      const double out = random.uniform(1.1, 2.0);
      Tree t;
      t.x = lp.right.x + std::sin(lp.heading) * out;
      t.y = lp.right.y - std::cos(lp.heading) * out;
      t.crown_radius = random.uniform(1.6, 2.6);
      t.trunk_height = random.uniform(1.8, 2.8);
      t.crown_height = random.uniform(2.8, 4.5);
      t.shade = static_cast<int>(random.index(4));
      if (near_lane(network, t.x, t.y, 0.8) || network.junction_at(t.x, t.y) >= 0) continue;
      if (near_building(scene, t.x, t.y, 0.5 * t.crown_radius) || near_posts(scene, t.x, t.y)) {
        continue;
      }
      const bool crowded = std::any_of(trees.begin(), trees.end(), [&](const Tree& o) {
        return std::hypot(o.x - t.x, o.y - t.y) < kTreeClearanceM;
      });
      if (!crowded) trees.push_back(t);
    }
  }
  return trees;
}

}  // namespace e2e::render
