// Everything that stands up: buildings (walls carry facade coordinates for the window patterns of
// the fragment shader), boxes, posts and poles (street lamps get an arm over the road), and the
// three lamps of every traffic-light head, which the shader lights from the frame's light states.
#include <cmath>
#include <numbers>

#include "core/base/seeded_random.hpp"
#include "core/render/scene_mesh_parts.hpp"
#include "core/render/tree_placement.hpp"

namespace e2e::render {

namespace {

constexpr int kPostSides = 5;
constexpr float kLampArmM = 1.6f;
constexpr float kLampDiscRadiusM = 0.16f;
constexpr float kLampSpacingM = 0.32f;
const Rgb8 kLampColors[3] = {{255, 22, 12}, {255, 180, 25}, {30, 255, 70}};  // top to bottom

Surface facade_surface(world::Material m) {
  switch (m) {
    case world::Material::kBrick:
      return Surface::kBrick;
    case world::Material::kPlaster:
      return Surface::kPlaster;
    case world::Material::kGlass:
      return Surface::kGlassFacade;
    default:
      return Surface::kMatte;
  }
}

Rgb8 roof_color(Rgb8 c) {
  Rgb8 out;
  for (std::size_t i = 0; i < 3; ++i) out[i] = static_cast<std::uint8_t>(40 + c[i] / 4);
  return out;
}

// Walls get uv = (bays along the wall, floors above the base); each wall holds a whole number of
// bays so windows never straddle a corner. Bay width and storey height vary per building.
void add_extrusion(const world::Extrusion& e, std::uint64_t seed, std::size_t index,
                   TiledMeshBuilder& out) {
  if (e.outline.size() < 3 || e.height <= 0) return;
  const bool building = e.kind == world::SceneKind::kBuilding;
  SeededRandom random(seed ^ (0xFACADEull + 0x9E3779B97F4A7C15ull * index));
  const double bay = random.uniform(2.8, 4.2);
  const double storey = random.uniform(3.0, 3.6);
  const Surface wall_surface = building ? facade_surface(e.material) : Surface::kMatte;
  const Rgb8 rgb = to_rgb8(e.color);
  const float z0 = static_cast<float>(e.base_z), z1 = static_cast<float>(e.base_z + e.height);
  const float floors = static_cast<float>(e.height / storey);
  MeshData m;
  const std::size_t n = e.outline.size();
  for (std::size_t i = 0; i < n; ++i) {
    const map::Point2& a = e.outline[i];
    const map::Point2& b = e.outline[(i + 1) % n];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len < 1e-4) continue;
    const float bays = static_cast<float>(std::max(1.0, std::round(len / bay)));
    const Vec3f pa{static_cast<float>(a.x), static_cast<float>(a.y), z0};
    const Vec3f pb{static_cast<float>(b.x), static_cast<float>(b.y), z0};
    add_quad(m, pa, pb, {pb.x, pb.y, z1}, {pa.x, pa.y, z1}, rgb, wall_surface,
             {{{0, 0}, {bays, 0}, {bays, floors}, {0, floors}}});
  }
  const Rgb8 top = building ? roof_color(rgb) : rgb;
  const Surface top_surface = building ? Surface::kRoof : Surface::kMatte;
  std::vector<std::uint32_t> ids(n);
  for (std::size_t i = 0; i < n; ++i) {
    ids[i] = m.add(
        make_vertex({static_cast<float>(e.outline[i].x), static_cast<float>(e.outline[i].y), z1},
                    {0, 0, 1}, top, top_surface));
  }
  for (const auto& t : e.triangles) {
    if (t[0] < n && t[1] < n && t[2] < n) m.triangle(ids[t[0]], ids[t[1]], ids[t[2]]);
  }
  out.add(m, Layer::kCaster);
}

Vec3f vec(const world::Vec3& v) {
  return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
}

void add_box_solid(const world::Box& b, TiledMeshBuilder& out) {
  MeshData m;
  add_box(
      m, vec(b.center), static_cast<float>(b.yaw),
      {static_cast<float>(b.half_x), static_cast<float>(b.half_y), static_cast<float>(b.half_z)},
      to_rgb8(b.color), Surface::kMatte, b.center.z - b.half_z > 0.05);
  out.add(m, Layer::kCaster);
}

// A lamp pole's arm reaches over the nearest carriageway, with the luminaire at its end.
void add_pole(const map::RoadNetwork& network, const world::Cylinder& c, TiledMeshBuilder& out) {
  MeshData m;
  const Rgb8 rgb = to_rgb8(c.color);
  add_prism(m, static_cast<float>(c.base.x), static_cast<float>(c.base.y),
            static_cast<float>(c.base_z), static_cast<float>(c.height),
            static_cast<float>(c.radius), kPostSides, rgb, Surface::kMatte);
  if (c.kind == world::SceneKind::kPole) {
    const map::Location loc = network.locate(c.base.x, c.base.y);
    if (loc.lane != map::kNoLane) {
      const map::LanePoint lp = network.lane_point(loc.lane, loc.dist);
      const double dx = lp.center.x - c.base.x, dy = lp.center.y - c.base.y;
      const double len = std::hypot(dx, dy);
      if (len > 0.5) {
        const float yaw = static_cast<float>(std::atan2(dy, dx));
        const float ux = static_cast<float>(dx / len), uy = static_cast<float>(dy / len);
        const float top = static_cast<float>(c.base_z + c.height);
        const float x = static_cast<float>(c.base.x), y = static_cast<float>(c.base.y);
        add_box(m, {x + ux * 0.5f * kLampArmM, y + uy * 0.5f * kLampArmM, top - 0.1f}, yaw,
                {0.5f * kLampArmM, 0.04f, 0.04f}, rgb, Surface::kMatte);
        add_box(m, {x + ux * kLampArmM, y + uy * kLampArmM, top - 0.16f}, yaw, {0.3f, 0.13f, 0.07f},
                {210, 210, 200}, Surface::kMatte);
      }
    }
  }
  out.add(m, Layer::kThinCaster);
}

void add_lamps(const world::LightHead& head, const world::Box& housing, TiledMeshBuilder& out) {
  MeshData m;
  const float c = std::cos(static_cast<float>(head.facing));
  const float s = std::sin(static_cast<float>(head.facing));
  const Vec3f normal{c, s, 0}, right{-s, c, 0}, up{0, 0, 1};
  const float spacing = std::min(kLampSpacingM, static_cast<float>(housing.half_z) * 0.64f);
  for (int slot = 0; slot < 3; ++slot) {
    const Vec3f center{static_cast<float>(head.lamp.x) + 0.006f * c,
                       static_cast<float>(head.lamp.y) + 0.006f * s,
                       static_cast<float>(head.lamp.z) + spacing * static_cast<float>(1 - slot)};
    add_disc(m, center, normal, right, up, kLampDiscRadiusM, 8, kLampColors[slot], Surface::kLamp,
             {static_cast<float>(head.light), static_cast<float>(slot)}, {0, 0});
  }
  out.add(m, Layer::kDetail);
}

// A trunk and a crown of two six-sided rings (a rounded spindle), smooth-shaded.
void add_tree(const Tree& t, TiledMeshBuilder& out) {
  static constexpr Rgb8 kGreens[4] = {{62, 96, 42}, {74, 110, 48}, {52, 84, 40}, {86, 112, 52}};
  MeshData trunk, m;
  const float x = static_cast<float>(t.x), y = static_cast<float>(t.y);
  add_prism(trunk, x, y, 0.0f, static_cast<float>(t.trunk_height + 0.5), 0.16f, 5, {88, 70, 52},
            Surface::kMatte);
  out.add(trunk, Layer::kThinCaster);
  const Rgb8 green = kGreens[t.shade & 3];
  const float r = static_cast<float>(t.crown_radius);
  const float z0 = static_cast<float>(t.trunk_height);
  const float h = static_cast<float>(t.crown_height);
  // Rings: (height share, radius share) from bottom to top.
  constexpr float kRings[2][2] = {{0.30f, 1.0f}, {0.72f, 0.78f}};
  constexpr int kSides = 6;
  const float step = 2.0f * std::numbers::pi_v<float> / kSides;
  const std::uint32_t bottom = m.add(make_vertex({x, y, z0}, {0, 0, -1}, green, Surface::kMatte));
  const std::uint32_t top = m.add(make_vertex({x, y, z0 + h}, {0, 0, 1}, green, Surface::kMatte));
  std::uint32_t ring[2][kSides];
  for (int k = 0; k < 2; ++k) {
    for (int i = 0; i < kSides; ++i) {
      const float a = step * static_cast<float>(i);
      const float c = std::cos(a), s = std::sin(a);
      const float nz = k == 0 ? -0.2f : 0.45f;
      ring[k][i] = m.add(
          make_vertex({x + r * kRings[k][1] * c, y + r * kRings[k][1] * s, z0 + h * kRings[k][0]},
                      {c, s, nz}, green, Surface::kMatte));
    }
  }
  for (int i = 0; i < kSides; ++i) {
    const int j = (i + 1) % kSides;
    m.triangle(bottom, ring[0][j], ring[0][i]);
    m.triangle(ring[0][i], ring[0][j], ring[1][j]);
    m.triangle(ring[0][i], ring[1][j], ring[1][i]);
    m.triangle(ring[1][i], ring[1][j], top);
  }
  out.add(m, Layer::kCaster);
}

}  // namespace

void add_structures(const map::RoadNetwork& network, const world::StaticScene& scene,
                    TiledMeshBuilder& out) {
  for (std::size_t i = 0; i < scene.extrusions.size(); ++i) {
    const world::Extrusion& e = scene.extrusions[i];
    const bool surface = e.kind == world::SceneKind::kRoad ||
                         e.kind == world::SceneKind::kJunction ||
                         e.kind == world::SceneKind::kSidewalk;
    if (!surface) add_extrusion(e, scene.seed, i, out);
  }
  for (const world::Box& b : scene.boxes) add_box_solid(b, out);
  for (const world::Cylinder& c : scene.cylinders) add_pole(network, c, out);
  for (const Tree& t : place_trees(network, scene)) add_tree(t, out);
  for (const world::LightHead& head : scene.light_heads) {
    if (head.housing >= 0 && static_cast<std::size_t>(head.housing) < scene.boxes.size()) {
      add_lamps(head, scene.boxes[static_cast<std::size_t>(head.housing)], out);
    }
  }
}

}  // namespace e2e::render
