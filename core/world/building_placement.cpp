// Buildings along every road's outer edges. A cursor walks each outermost lane's outer border and
// tries a box of random frontage, depth and height a random setback behind it; a box is kept only
// when none of its points lies on or near a lane (of any type) or inside a junction and it does not
// overlap a building already placed. Everything depends only on the network and the seed, so a
// loaded town gets buildings just as a generated one.
#include <algorithm>
#include <cmath>

#include "core/world/static_scene_parts.hpp"

namespace e2e::world {

namespace {

constexpr double kLaneClearanceM = 0.5;
constexpr double kBuildingGapM = 0.6;
constexpr double kProbeStepM = 1.5;
constexpr double kRetryStepM = 2.0;

struct Footprint {
  map::Point2 center, axis;  // axis: unit vector along the frontage
  double half_w = 0, half_d = 0;
};

// Separating-axis test of two oriented rectangles, each grown by half the gap.
bool overlaps(const Footprint& a, const Footprint& b) {
  const double g = 0.5 * kBuildingGapM;
  const double dx = b.center.x - a.center.x, dy = b.center.y - a.center.y;
  const double ra = std::hypot(a.half_w, a.half_d) + g, rb = std::hypot(b.half_w, b.half_d) + g;
  if (dx * dx + dy * dy > (ra + rb) * (ra + rb)) return false;
  const map::Point2 axes[4] = {a.axis, {-a.axis.y, a.axis.x}, b.axis, {-b.axis.y, b.axis.x}};
  for (const map::Point2& n : axes) {
    const auto extent = [&n, g](const Footprint& f) {
      const double along = std::abs(f.axis.x * n.x + f.axis.y * n.y);
      const double across = std::abs(-f.axis.y * n.x + f.axis.x * n.y);
      return (f.half_w + g) * along + (f.half_d + g) * across;
    };
    if (std::abs(dx * n.x + dy * n.y) > extent(a) + extent(b)) return false;
  }
  return true;
}

bool clear_of_roads(const map::RoadNetwork& network, const Footprint& f) {
  const map::Point2 side{-f.axis.y, f.axis.x};
  const int nw = static_cast<int>(std::ceil(2 * f.half_w / kProbeStepM));
  const int nd = static_cast<int>(std::ceil(2 * f.half_d / kProbeStepM));
  for (int i = 0; i <= nw; ++i) {
    const double a = -f.half_w + 2 * f.half_w * i / nw;
    for (int j = 0; j <= nd; ++j) {
      const double b = -f.half_d + 2 * f.half_d * j / nd;
      const double x = f.center.x + a * f.axis.x + b * side.x;
      const double y = f.center.y + a * f.axis.y + b * side.y;
      if (near_lane(network, x, y, kLaneClearanceM, map::LaneSet::kAll)) return false;
      if (network.junction_at(x, y) >= 0) return false;
    }
  }
  return true;
}

void style(SeededRandom& random, double height, Extrusion& e) {
  static constexpr Rgb kBricks[] = {{150, 75, 55}, {125, 60, 45}, {170, 100, 70}, {110, 85, 70}};
  static constexpr Rgb kPlasters[] = {
      {225, 215, 190}, {200, 200, 195}, {235, 225, 210}, {190, 170, 140}, {210, 190, 170}};
  static constexpr Rgb kGlasses[] = {{90, 110, 130}, {110, 125, 140}, {70, 90, 105}};
  if (height > 18.0 && random.chance(0.6)) {
    e.material = Material::kGlass;
    e.color = kGlasses[random.index(std::size(kGlasses))];
  } else if (random.chance(0.45)) {
    e.material = Material::kBrick;
    e.color = kBricks[random.index(std::size(kBricks))];
  } else {
    e.material = Material::kPlaster;
    e.color = kPlasters[random.index(std::size(kPlasters))];
  }
}

Extrusion to_extrusion(const Footprint& f, double height) {
  Extrusion e;
  e.kind = SceneKind::kBuilding;
  const map::Point2 side{-f.axis.y, f.axis.x};
  const double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};  // counter-clockwise
  for (const auto& c : corners) {
    const double a = c[0] * f.half_w, b = c[1] * f.half_d;
    e.outline.push_back(
        {f.center.x + a * f.axis.x + b * side.x, f.center.y + a * f.axis.y + b * side.y});
  }
  e.triangles = {{0, 1, 2}, {0, 2, 3}};
  e.height = height;
  return e;
}

void line_road_edge(const map::RoadNetwork& network, const map::Lane& lane, SeededRandom& random,
                    std::vector<Footprint>& placed, StaticScene& scene) {
  double d = random.uniform(0.0, 4.0);
  while (d < lane.length) {
    const double half_w = 0.5 * random.uniform(8.0, 20.0);
    const double half_d = 0.5 * random.uniform(8.0, 16.0);
    const double setback = random.uniform(1.0, 4.0);
    const double height =
        random.chance(0.25) ? random.uniform(15.0, 30.0) : random.uniform(5.0, 14.0);
    // The lane's right border, seen in its driving direction, is the road's outer edge.
    const map::LanePoint lp = network.lane_point(lane.id, std::min(d + half_w, lane.length));
    Footprint f;
    f.axis = {std::cos(lp.heading), std::sin(lp.heading)};
    const map::Point2 out{f.axis.y, -f.axis.x};
    f.center = {lp.right.x + (setback + half_d) * out.x, lp.right.y + (setback + half_d) * out.y};
    f.half_w = half_w;
    f.half_d = half_d;
    const bool free = clear_of_roads(network, f) &&
                      std::none_of(placed.begin(), placed.end(),
                                   [&f](const Footprint& p) { return overlaps(p, f); });
    if (!free) {
      d += kRetryStepM;
      continue;
    }
    placed.push_back(f);
    Extrusion e = to_extrusion(f, height);
    style(random, height, e);
    scene.extrusions.push_back(std::move(e));
    d += 2 * half_w + random.uniform(0.5, 4.0);
  }
}

}  // namespace

void add_buildings(const map::RoadNetwork& network, SeededRandom& random, StaticScene& scene) {
  std::vector<Footprint> placed;
  for (const map::Lane& lane : network.lanes()) {
    // Outermost lanes outside junctions: nothing lies to their right on the same road.
    if (lane.junction >= 0 || lane.right != map::kNoLane || lane.samples.size() < 2) continue;
    line_road_edge(network, lane, random, placed, scene);
  }
}

}  // namespace e2e::world
