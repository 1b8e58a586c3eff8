// Lane surfaces as flat or raised strips. A lane's samples give matching points on its two
// borders, so the top face triangulates as a strip without a general polygon triangulator.
#include <cmath>

#include "core/world/static_scene_parts.hpp"

namespace e2e::world {

namespace {

double cross(const map::Point2& o, const map::Point2& a, const map::Point2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Outline: the right border entry to exit, then the left border back (counter-clockwise).
Extrusion lane_strip(const map::Lane& lane, bool relief) {
  Extrusion e;
  const std::size_t n = lane.samples.size();
  e.outline.reserve(2 * n);
  for (std::size_t i = 0; i < n; ++i) e.outline.push_back(lane.samples[i].right);
  for (std::size_t i = n; i-- > 0;) e.outline.push_back(lane.samples[i].left);
  const auto right = [](std::size_t i) { return static_cast<std::uint32_t>(i); };
  const auto left = [n](std::size_t i) { return static_cast<std::uint32_t>(2 * n - 1 - i); };
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const std::array<std::uint32_t, 3> t1{right(i), right(i + 1), left(i + 1)};
    const std::array<std::uint32_t, 3> t2{right(i), left(i + 1), left(i)};
    for (const auto& t : {t1, t2}) {
      // Zero-width ends (lanes that open or close) give degenerate triangles; drop them.
      if (cross(e.outline[t[0]], e.outline[t[1]], e.outline[t[2]]) > 1e-6) e.triangles.push_back(t);
    }
  }
  if (relief) {
    e.outline_z.reserve(2 * n);
    for (std::size_t i = 0; i < n; ++i) e.outline_z.push_back(lane.samples[i].z_right);
    for (std::size_t i = n; i-- > 0;) e.outline_z.push_back(lane.samples[i].z_left);
  }
  e.lane = lane.id;
  e.junction = lane.junction;
  return e;
}

}  // namespace

void add_lane_surfaces(const map::RoadNetwork& network, StaticScene& scene) {
  for (const map::Lane& lane : network.lanes()) {
    if (lane.samples.size() < 2) continue;
    Extrusion e = lane_strip(lane, network.has_relief());
    if (e.triangles.empty()) continue;
    if (lane.type == map::odr::LaneType::kSidewalk) {
      e.kind = SceneKind::kSidewalk;
      e.material = Material::kConcrete;
      e.color = {170, 168, 160};
      e.height = kSidewalkHeightM;
    } else {
      e.kind = lane.junction >= 0 ? SceneKind::kJunction : SceneKind::kRoad;
      e.material = Material::kAsphalt;
      e.color = {64, 64, 66};
      e.height = 0;
    }
    scene.extrusions.push_back(std::move(e));
  }
}

}  // namespace e2e::world
