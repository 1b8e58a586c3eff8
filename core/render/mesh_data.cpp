#include "core/render/mesh_data.hpp"

#include <algorithm>
#include <cmath>

namespace e2e::render {

namespace {

std::int8_t snorm8(float v) {
  return static_cast<std::int8_t>(std::lround(std::clamp(v, -1.0f, 1.0f) * 127.0f));
}

}  // namespace

std::uint32_t MeshData::add(const Vertex& v) {
  vertices.push_back(v);
  return static_cast<std::uint32_t>(vertices.size() - 1);
}

void MeshData::triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  indices.insert(indices.end(), {a, b, c});
}

Vertex make_vertex(Vec3f position, Vec3f normal, std::array<std::uint8_t, 3> rgb, Surface surface,
                   std::array<float, 2> uv) {
  Vertex v;
  v.position = {position.x, position.y, position.z};
  const float len = std::sqrt(normal.x * normal.x + normal.y * normal.y + normal.z * normal.z);
  const float k = len > 0 ? 1.0f / len : 0.0f;
  v.normal = {snorm8(normal.x * k), snorm8(normal.y * k), snorm8(normal.z * k), 0};
  v.color = {rgb[0], rgb[1], rgb[2], static_cast<std::uint8_t>(surface)};
  v.uv = uv;
  return v;
}

}  // namespace e2e::render
