#include "core/render/mesh_shapes.hpp"

#include <cmath>
#include <numbers>

namespace e2e::render {

namespace {

Vec3f sub(Vec3f a, Vec3f b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
Vec3f cross(Vec3f a, Vec3f b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

}  // namespace

void add_quad(MeshData& mesh, Vec3f a, Vec3f b, Vec3f c, Vec3f d, Rgb8 rgb, Surface surface,
              std::array<std::array<float, 2>, 4> uv) {
  const Vec3f n = cross(sub(b, a), sub(d, a));
  const std::uint32_t i0 = mesh.add(make_vertex(a, n, rgb, surface, uv[0]));
  const std::uint32_t i1 = mesh.add(make_vertex(b, n, rgb, surface, uv[1]));
  const std::uint32_t i2 = mesh.add(make_vertex(c, n, rgb, surface, uv[2]));
  const std::uint32_t i3 = mesh.add(make_vertex(d, n, rgb, surface, uv[3]));
  mesh.triangle(i0, i1, i2);
  mesh.triangle(i0, i2, i3);
}

void add_box(MeshData& mesh, Vec3f center, float yaw, Vec3f half, Rgb8 rgb, Surface surface,
             bool bottom) {
  const float c = std::cos(yaw), s = std::sin(yaw);
  const auto corner = [&](float sx, float sy, float sz) {
    const float lx = sx * half.x, ly = sy * half.y;
    return Vec3f{center.x + c * lx - s * ly, center.y + s * lx + c * ly, center.z + sz * half.z};
  };
  // Faces listed counter-clockwise seen from outside.
  add_quad(mesh, corner(1, -1, -1), corner(1, 1, -1), corner(1, 1, 1), corner(1, -1, 1), rgb,
           surface);  // +x
  add_quad(mesh, corner(-1, 1, -1), corner(-1, -1, -1), corner(-1, -1, 1), corner(-1, 1, 1), rgb,
           surface);  // -x
  add_quad(mesh, corner(1, 1, -1), corner(-1, 1, -1), corner(-1, 1, 1), corner(1, 1, 1), rgb,
           surface);  // +y
  add_quad(mesh, corner(-1, -1, -1), corner(1, -1, -1), corner(1, -1, 1), corner(-1, -1, 1), rgb,
           surface);  // -y
  add_quad(mesh, corner(-1, -1, 1), corner(1, -1, 1), corner(1, 1, 1), corner(-1, 1, 1), rgb,
           surface);  // top
  if (bottom) {
    add_quad(mesh, corner(-1, 1, -1), corner(1, 1, -1), corner(1, -1, -1), corner(-1, -1, -1), rgb,
             surface);
  }
}

void add_prism(MeshData& mesh, float x, float y, float z0, float height, float radius, int sides,
               Rgb8 rgb, Surface surface) {
  const float step = 2.0f * std::numbers::pi_v<float> / static_cast<float>(sides);
  const float z1 = z0 + height;
  for (int i = 0; i < sides; ++i) {
    const float a0 = step * static_cast<float>(i), a1 = step * static_cast<float>(i + 1);
    const Vec3f p0{x + radius * std::cos(a0), y + radius * std::sin(a0), z0};
    const Vec3f p1{x + radius * std::cos(a1), y + radius * std::sin(a1), z0};
    // Smooth normals along the side so thin poles do not look faceted.
    const std::uint32_t b0 =
        mesh.add(make_vertex(p0, {std::cos(a0), std::sin(a0), 0}, rgb, surface));
    const std::uint32_t b1 =
        mesh.add(make_vertex(p1, {std::cos(a1), std::sin(a1), 0}, rgb, surface));
    const std::uint32_t t0 =
        mesh.add(make_vertex({p0.x, p0.y, z1}, {std::cos(a0), std::sin(a0), 0}, rgb, surface));
    const std::uint32_t t1 =
        mesh.add(make_vertex({p1.x, p1.y, z1}, {std::cos(a1), std::sin(a1), 0}, rgb, surface));
    mesh.triangle(b0, b1, t1);
    mesh.triangle(b0, t1, t0);
  }
}

void add_disc(MeshData& mesh, Vec3f center, Vec3f normal, Vec3f right, Vec3f up, float radius,
              int sides, Rgb8 rgb, Surface surface, std::array<float, 2> uv_center,
              std::array<float, 2> uv_radius) {
  const std::uint32_t mid = mesh.add(make_vertex(center, normal, rgb, surface, uv_center));
  const float step = 2.0f * std::numbers::pi_v<float> / static_cast<float>(sides);
  std::uint32_t first = 0, previous = 0;
  for (int i = 0; i < sides; ++i) {
    const float a = step * static_cast<float>(i);
    const float cx = std::cos(a), cy = std::sin(a);
    const Vec3f p{center.x + radius * (cx * right.x + cy * up.x),
                  center.y + radius * (cx * right.y + cy * up.y),
                  center.z + radius * (cx * right.z + cy * up.z)};
    const std::uint32_t v =
        mesh.add(make_vertex(p, normal, rgb, surface,
                             {uv_center[0] + uv_radius[0] * cx, uv_center[1] - uv_radius[1] * cy}));
    if (i == 0) {
      first = v;
    } else {
      mesh.triangle(mid, previous, v);
    }
    previous = v;
  }
  mesh.triangle(mid, previous, first);
}

}  // namespace e2e::render
