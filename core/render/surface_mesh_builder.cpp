// Flat surfaces of the town. Lane surfaces are rebuilt from the lanes the static scene names, with
// simplified samples (the scene's strips keep every 0.5 m sample); junctions are drawn as their
// outline once instead of as a dozen overlapping connecting lanes, which the rasteriser would
// shade over and over.
#include <algorithm>
#include <cmath>

#include "core/render/polyline_simplify.hpp"
#include "core/render/scene_mesh_parts.hpp"

namespace e2e::render {

namespace {

constexpr double kEdgeToleranceM = 0.02;
constexpr double kMaxSegmentM = 16.0;
constexpr double kGroundTileM = 32.0;
const Rgb8 kGroundColor{92, 98, 74};

Vec3f at(const map::Point2& p, float z) {
  return {static_cast<float>(p.x), static_cast<float>(p.y), z};
}

Rgb8 lighter(Rgb8 c, int amount) {
  Rgb8 out;
  for (int i = 0; i < 3; ++i)
    out[static_cast<std::size_t>(i)] =
        static_cast<std::uint8_t>(std::min(255, c[static_cast<std::size_t>(i)] + amount));
  return out;
}

// A vertical wall from a to b (counter-clockwise seen from outside when a -> b runs with the
// outside on the right).
void wall(MeshData& m, const map::Point2& a, const map::Point2& b, float z0, float z1, Rgb8 rgb,
          Surface surface) {
  if (std::hypot(b.x - a.x, b.y - a.y) < 1e-4) return;
  add_quad(m, at(a, z0), at(b, z0), at(b, z1), at(a, z1), rgb, surface);
}

// On a road with relief every sample is kept: the simplification is planar and would cut the
// road's vertical curves into chords.
std::vector<std::size_t> kept_samples(const map::Lane& lane, bool relief) {
  if (!relief) return simplify_lane(lane.samples, kEdgeToleranceM, kMaxSegmentM);
  std::vector<std::size_t> all(lane.samples.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  return all;
}

// The slab under a raised road: its two side faces and its underside, so that from the road
// below the deck hides the sky and the road above it.
void add_deck(const map::Lane& lane, const std::vector<std::size_t>& keep, TiledMeshBuilder& out) {
  const Rgb8 rgb{150, 148, 142};
  const auto top = [](const map::Point2& p, double z) { return at(p, static_cast<float>(z)); };
  const auto bottom = [](const map::Point2& p, double z) {
    return at(p, static_cast<float>(z - world::kDeckThicknessM));
  };
  MeshData m;
  for (std::size_t i = 1; i < keep.size(); ++i) {
    const map::LanePoint& a = lane.samples[keep[i - 1]];
    const map::LanePoint& b = lane.samples[keep[i]];
    if (std::max({a.z_left, a.z_right, b.z_left, b.z_right}) < world::kDeckMinHeightM) continue;
    add_quad(m, top(a.right, a.z_right), bottom(a.right, a.z_right), bottom(b.right, b.z_right),
             top(b.right, b.z_right), rgb, Surface::kMatte);
    add_quad(m, top(b.left, b.z_left), bottom(b.left, b.z_left), bottom(a.left, a.z_left),
             top(a.left, a.z_left), rgb, Surface::kMatte);
    add_quad(m, bottom(a.left, a.z_left), bottom(b.left, b.z_left), bottom(b.right, b.z_right),
             bottom(a.right, a.z_right), rgb, Surface::kMatte);
  }
  out.add(m, Layer::kThinCaster);
}

void add_lane_surface(const map::Lane& lane, const world::Extrusion& e, bool relief,
                      TiledMeshBuilder& out) {
  const std::vector<std::size_t> keep = kept_samples(lane, relief);
  const bool sidewalk = e.kind == world::SceneKind::kSidewalk;
  const float z = static_cast<float>(e.base_z + e.height);
  const Rgb8 rgb = to_rgb8(e.color);
  const Surface surface = sidewalk ? Surface::kSidewalk : Surface::kRoad;
  MeshData m;
  // uv: world x, y, so the slab pattern of sidewalks does not depend on how the lane was cut.
  const auto vertex = [&](const map::Point2& p, double rise) {
    const float zr = relief ? z + static_cast<float>(rise) : z;
    return m.add(make_vertex(at(p, zr), {0, 0, 1}, rgb, surface,
                             {static_cast<float>(p.x), static_cast<float>(p.y)}));
  };
  std::uint32_t prev_l = vertex(lane.samples[keep[0]].left, lane.samples[keep[0]].z_left);
  std::uint32_t prev_r = vertex(lane.samples[keep[0]].right, lane.samples[keep[0]].z_right);
  for (std::size_t i = 1; i < keep.size(); ++i) {
    const std::uint32_t l = vertex(lane.samples[keep[i]].left, lane.samples[keep[i]].z_left);
    const std::uint32_t r = vertex(lane.samples[keep[i]].right, lane.samples[keep[i]].z_right);
    // Seen in the driving direction the right border is on the right: r_prev, r, l is CCW.
    m.triangle(prev_r, r, l);
    m.triangle(prev_r, l, prev_l);
    prev_l = l;
    prev_r = r;
  }
  out.add(m, sidewalk ? Layer::kSidewalk : Layer::kRoad);
  if (relief && !sidewalk) add_deck(lane, keep, out);
  if (sidewalk && e.height > 0 && !relief) {
    // The curb on the road side (left border) and the ends. The outer edge faces away from every
    // street, so it is left out. A curb is a thin solid: a few centimetres of shadow, under a
    // pixel high from afar.
    MeshData curbs;
    const Rgb8 curb = lighter(rgb, 22);
    const float z0 = static_cast<float>(e.base_z);
    for (std::size_t i = 1; i < keep.size(); ++i) {
      wall(curbs, lane.samples[keep[i]].left, lane.samples[keep[i - 1]].left, z0, z, curb,
           Surface::kMatte);
    }
    const map::LanePoint& first = lane.samples[keep.front()];
    const map::LanePoint& last = lane.samples[keep.back()];
    wall(curbs, first.left, first.right, z0, z, curb, Surface::kMatte);
    wall(curbs, last.right, last.left, z0, z, curb, Surface::kMatte);
    out.add(curbs, Layer::kThinCaster);
  }
}

void add_junction_surface(const map::JunctionInfo& j, Rgb8 rgb, TiledMeshBuilder& out) {
  if (j.outline.size() < 3) return;
  MeshData m;
  const auto vertex = [&](const map::Point2& p) {
    return m.add(make_vertex(at(p, 0.0f), {0, 0, 1}, rgb, Surface::kRoad,
                             {static_cast<float>(p.x), static_cast<float>(p.y)}));
  };
  // Convex and counter-clockwise: a fan around the centre keeps triangles small for the tiles.
  const std::uint32_t c = vertex(j.center);
  const std::uint32_t first = vertex(j.outline[0]);
  std::uint32_t prev = first;
  for (std::size_t i = 1; i < j.outline.size(); ++i) {
    const std::uint32_t v = vertex(j.outline[i]);
    m.triangle(c, prev, v);
    prev = v;
  }
  m.triangle(c, prev, first);
  out.add(m, Layer::kRoad);
}

void add_ground(const map::Bounds& b, TiledMeshBuilder& out) {
  MeshData m;
  const int nx = std::max(1, static_cast<int>(std::ceil((b.max_x - b.min_x) / kGroundTileM)));
  const int ny = std::max(1, static_cast<int>(std::ceil((b.max_y - b.min_y) / kGroundTileM)));
  const float dx = static_cast<float>(b.max_x - b.min_x) / static_cast<float>(nx);
  const float dy = static_cast<float>(b.max_y - b.min_y) / static_cast<float>(ny);
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      const float x0 = static_cast<float>(b.min_x) + dx * static_cast<float>(i);
      const float y0 = static_cast<float>(b.min_y) + dy * static_cast<float>(j);
      add_quad(m, {x0, y0, kGroundZ}, {x0 + dx, y0, kGroundZ}, {x0 + dx, y0 + dy, kGroundZ},
               {x0, y0 + dy, kGroundZ}, kGroundColor, Surface::kMatte,
               {{{x0, y0}, {x0 + dx, y0}, {x0 + dx, y0 + dy}, {x0, y0 + dy}}});
    }
  }
  out.add(m, Layer::kGround);
}

}  // namespace

Rgb8 to_rgb8(const world::Rgb& c) {
  return {c[0], c[1], c[2]};
}

void add_surfaces(const map::RoadNetwork& network, const world::StaticScene& scene,
                  TiledMeshBuilder& out) {
  add_ground(scene.ground, out);
  std::vector<Rgb8> junction_color(network.junctions().size(), Rgb8{64, 64, 66});
  for (const world::Extrusion& e : scene.extrusions) {
    const bool lane_surface = e.kind == world::SceneKind::kRoad ||
                              e.kind == world::SceneKind::kJunction ||
                              e.kind == world::SceneKind::kSidewalk;
    if (!lane_surface || e.lane == map::kNoLane) continue;
    // With relief the junction's lanes are drawn each at its height, not as one flat outline.
    if (e.kind == world::SceneKind::kJunction && !network.has_relief()) {
      if (e.junction >= 0 && static_cast<std::size_t>(e.junction) < junction_color.size()) {
        junction_color[static_cast<std::size_t>(e.junction)] = to_rgb8(e.color);
      }
      continue;
    }
    const map::Lane& lane = network.lane(e.lane);
    if (lane.samples.size() >= 2) add_lane_surface(lane, e, network.has_relief(), out);
  }
  for (std::size_t j = 0; j < network.junctions().size() && !network.has_relief(); ++j) {
    add_junction_surface(network.junctions()[j], junction_color[j], out);
  }
}

}  // namespace e2e::render
