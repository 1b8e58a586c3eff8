#include "core/render/car_mesh_builder.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include "core/render/mesh_shapes.hpp"

namespace e2e::render {

namespace {

struct XZ {
  float x, z;
};

const Rgb8 kPaintWhite{255, 255, 255};  // multiplied by the instance colour
const Rgb8 kGlass{28, 34, 42};
const Rgb8 kTyre{26, 26, 26};
const Rgb8 kHub{150, 150, 155};
const Rgb8 kUnder{40, 40, 42};

// A side profile in the x-z plane (counter-clockwise with x right and z up, as seen from -y)
// extruded over [-hy, hy].
// `side_surface` paints both flat sides, `rim` gives each perimeter edge its look.
void extrude_profile(MeshData& m, const std::vector<XZ>& p, float hy, Rgb8 side_rgb,
                     Surface side_surface, const std::vector<std::pair<Rgb8, Surface>>& rim) {
  const std::size_t n = p.size();
  float cx = 0, cz = 0;
  for (const XZ& q : p) cx += q.x / static_cast<float>(n), cz += q.z / static_cast<float>(n);
  for (const float side : {1.0f, -1.0f}) {
    const std::uint32_t c =
        m.add(make_vertex({cx, side * hy, cz}, {0, side, 0}, side_rgb, side_surface));
    std::vector<std::uint32_t> ring;
    for (const XZ& q : p) {
      ring.push_back(
          m.add(make_vertex({q.x, side * hy, q.z}, {0, side, 0}, side_rgb, side_surface)));
    }
    for (std::size_t i = 0; i < n; ++i) {
      // Seen from +y the profile runs clockwise, so that side takes it reversed.
      if (side > 0) {
        m.triangle(c, ring[(i + 1) % n], ring[i]);
      } else {
        m.triangle(c, ring[i], ring[(i + 1) % n]);
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const XZ a = p[i], b = p[(i + 1) % n];
    const auto& [rgb, surface] = rim[i % rim.size()];
    add_quad(m, {a.x, hy, a.z}, {b.x, hy, b.z}, {b.x, -hy, b.z}, {a.x, -hy, a.z}, rgb, surface);
  }
}

// A wheel: a cylinder about the y axis, its tread and its outer face (a grey hub fading to the
// black tyre).
void add_wheel(MeshData& m, float x, float y_inner, float y_outer, float z, float r) {
  constexpr int kSides = 6;
  const float step = 2.0f * std::numbers::pi_v<float> / kSides;
  const float out = y_outer > y_inner ? 1.0f : -1.0f;
  const std::uint32_t hub = m.add(make_vertex({x, y_outer, z}, {0, out, 0}, kHub, Surface::kMatte));
  for (int i = 0; i < kSides; ++i) {
    const float a0 = step * static_cast<float>(i), a1 = a0 + step;
    const Vec3f n0{std::cos(a0), 0, std::sin(a0)}, n1{std::cos(a1), 0, std::sin(a1)};
    const XZ p0{x + r * n0.x, z + r * n0.z}, p1{x + r * n1.x, z + r * n1.z};
    const std::uint32_t i0 = m.add(make_vertex({p0.x, y_inner, p0.z}, n0, kTyre, Surface::kMatte));
    const std::uint32_t i1 = m.add(make_vertex({p0.x, y_outer, p0.z}, n0, kTyre, Surface::kMatte));
    const std::uint32_t i2 = m.add(make_vertex({p1.x, y_outer, p1.z}, n1, kTyre, Surface::kMatte));
    const std::uint32_t i3 = m.add(make_vertex({p1.x, y_inner, p1.z}, n1, kTyre, Surface::kMatte));
    const std::uint32_t f0 =
        m.add(make_vertex({p0.x, y_outer, p0.z}, {0, out, 0}, kTyre, Surface::kMatte));
    const std::uint32_t f1 =
        m.add(make_vertex({p1.x, y_outer, p1.z}, {0, out, 0}, kTyre, Surface::kMatte));
    // Angles run counter-clockwise in the x-z plane seen from -y.
    if (out > 0) {
      m.triangle(i0, i1, i2);
      m.triangle(i0, i2, i3);
      m.triangle(hub, f1, f0);
    } else {
      m.triangle(i0, i2, i1);
      m.triangle(i0, i3, i2);
      m.triangle(hub, f0, f1);
    }
  }
}

}  // namespace

MeshData build_car_mesh(std::size_t* distant_indices) {
  MeshData m;
  const std::pair<Rgb8, Surface> paint{kPaintWhite, Surface::kPaint};
  const std::pair<Rgb8, Surface> under{kUnder, Surface::kMatte};
  // Lower body: bumpers, hood, boot. Edges in profile order: bottom, front, hood front, hood,
  // cabin base, boot, rear.
  extrude_profile(m,
                  {{-2.30f, 0.30f},
                   {2.30f, 0.30f},
                   {2.30f, 0.62f},
                   {2.08f, 0.82f},
                   {0.78f, 0.90f},
                   {-1.50f, 0.92f},
                   {-2.22f, 0.88f},
                   {-2.30f, 0.66f}},
                  0.93f, kPaintWhite, Surface::kPaint,
                  {under, paint, paint, paint, paint, paint, paint, paint});
  // Cabin: windscreen, roof, rear window; the sides are glass.
  const std::pair<Rgb8, Surface> glass{kGlass, Surface::kCarGlass};
  extrude_profile(m, {{-1.62f, 0.91f}, {0.84f, 0.90f}, {-0.05f, 1.47f}, {-1.28f, 1.47f}}, 0.80f,
                  kGlass, Surface::kCarGlass, {under, glass, paint, glass});
  // Head lights (uv.x 0) at the front, brake lights (uv.x 1) at the back.
  for (const float side : {1.0f, -1.0f}) {
    const float y0 = side * 0.52f, y1 = side * 0.84f;
    const float ya = side > 0 ? y0 : y1, yb = side > 0 ? y1 : y0;
    add_quad(m, {2.305f, ya, 0.46f}, {2.305f, yb, 0.46f}, {2.305f, yb, 0.60f}, {2.305f, ya, 0.60f},
             {255, 250, 225}, Surface::kCarLight, {{{0, 0}, {0, 0}, {0, 0}, {0, 0}}});
    add_quad(m, {-2.305f, yb, 0.50f}, {-2.305f, ya, 0.50f}, {-2.305f, ya, 0.64f},
             {-2.305f, yb, 0.64f}, {235, 20, 20}, Surface::kCarLight,
             {{{1, 0}, {1, 0}, {1, 0}, {1, 0}}});
  }
  // Wheels last (see kCarDistantIndices), outer faces just outside the body.
  const std::size_t without_wheels = m.indices.size();
  for (const float x : {1.40f, -1.40f}) {
    add_wheel(m, x, 0.72f, 0.955f, 0.34f, 0.34f);
    add_wheel(m, x, -0.72f, -0.955f, 0.34f, 0.34f);
  }
  if (distant_indices != nullptr) *distant_indices = without_wheels;
  return m;
}

}  // namespace e2e::render
