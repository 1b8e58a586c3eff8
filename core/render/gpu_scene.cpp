#include "core/render/gpu_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>

#include "core/render/car_mesh_builder.hpp"
#include "core/render/scene_shaders.hpp"
#include "core/render/sky_noise.hpp"
#include "core/render/vehicle_shadows.hpp"

namespace e2e::render {

namespace {

struct VehicleInstance {
  float position[4];  // xyz, w braking
  float rotation[4];  // quaternion x, y, z, w
  float scale[4];     // of the reference car
  std::uint8_t color[4];
};
static_assert(sizeof(VehicleInstance) == 52, "instance attribute layout");

void upload_mesh(const std::vector<Vertex>& vertices, const std::vector<std::uint32_t>& indices,
                 GLuint vao, GLuint vbo, GLuint ibo) {
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
               vertices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
               GL_STATIC_DRAW);
  const auto stride = static_cast<GLsizei>(sizeof(Vertex));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(Vertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_BYTE, GL_TRUE, stride,
                        reinterpret_cast<const void*>(offsetof(Vertex, normal)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride,
                        reinterpret_cast<const void*>(offsetof(Vertex, color)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 2, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(Vertex, uv)));
}

void texture_2d(GLuint tex, GLenum internal, int w, int h, GLenum format, const void* data,
                GLenum wrap) {
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal), w, h, 0, format, GL_UNSIGNED_BYTE,
               data);
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, static_cast<GLint>(wrap));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, static_cast<GLint>(wrap));
  glBindTexture(GL_TEXTURE_2D, 0);
}

// Instance attributes 4..7 of the bound vertex array from the bound array buffer at `base`.
void set_instance_attributes(std::size_t base) {
  const auto stride = static_cast<GLsizei>(sizeof(VehicleInstance));
  const std::size_t offsets[4] = {
      offsetof(VehicleInstance, position), offsetof(VehicleInstance, rotation),
      offsetof(VehicleInstance, scale), offsetof(VehicleInstance, color)};
  for (GLuint i = 0; i < 4; ++i) {
    const void* at = reinterpret_cast<const void*>(base + offsets[i]);
    if (i < 3) {
      glVertexAttribPointer(4 + i, 4, GL_FLOAT, GL_FALSE, stride, at);
    } else {
      glVertexAttribPointer(4 + i, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, at);
    }
  }
}

}  // namespace

GpuScene::GpuScene(const SceneMeshes& meshes, double detail_range_m)
    : tiles_(meshes.tiles.tiles),
      static_indices_(meshes.tiles.indices.size()),
      static_vao_(make_vertex_array()),
      sign_vao_(make_vertex_array()),
      car_vao_(make_vertex_array()),
      car_shadow_vao_(make_vertex_array()),
      static_vbo_(make_buffer()),
      static_ibo_(make_buffer()),
      sign_vbo_(make_buffer()),
      sign_ibo_(make_buffer()),
      car_vbo_(make_buffer()),
      car_ibo_(make_buffer()),
      instance_vbo_(make_buffer()),
      car_shadow_vbo_(make_buffer()),
      atlas_(make_texture()),
      noise_(make_texture()),
      detail_range_m_(detail_range_m) {
  upload_mesh(meshes.tiles.vertices, meshes.tiles.indices, static_vao_.get(), static_vbo_.get(),
              static_ibo_.get());
  upload_mesh(meshes.sign_faces.vertices, meshes.sign_faces.indices, sign_vao_.get(),
              sign_vbo_.get(), sign_ibo_.get());
  sign_indices_ = static_cast<GLsizei>(meshes.sign_faces.indices.size());
  std::size_t distant = 0;
  const MeshData car = build_car_mesh(&distant);
  upload_mesh(car.vertices, car.indices, car_vao_.get(), car_vbo_.get(), car_ibo_.get());
  car_indices_ = static_cast<GLsizei>(car.indices.size());
  distant_car_indices_ = static_cast<GLsizei>(distant);

  glBindBuffer(GL_ARRAY_BUFFER, instance_vbo_.get());
  glBufferData(GL_ARRAY_BUFFER, sizeof(VehicleInstance), nullptr, GL_STREAM_DRAW);
  set_instance_attributes(0);
  for (GLuint i = 0; i < 4; ++i) {
    glEnableVertexAttribArray(4 + i);
    glVertexAttribDivisor(4 + i, 1);
  }
  glBindVertexArray(car_shadow_vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, car_shadow_vbo_.get());
  glBufferData(GL_ARRAY_BUFFER, 3 * sizeof(float), nullptr, GL_STREAM_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);

  texture_2d(atlas_.get(), GL_RGBA8, meshes.atlas.width, meshes.atlas.height, GL_RGBA,
             meshes.atlas.rgba.data(), GL_CLAMP_TO_EDGE);
  const std::vector<std::uint8_t> noise = make_sky_noise();
  texture_2d(noise_.get(), GL_R8, kSkyNoiseSize, kSkyNoiseSize, GL_RED, noise.data(), GL_REPEAT);
  // The sky samples one mip level: trilinear filtering would double its texture work.
  glBindTexture(GL_TEXTURE_2D, noise_.get());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
  for (const TileRange& t : tiles_) {
    if (t.casters == 0) continue;
    caster_bounds_.grow(t.bounds.min);
    caster_bounds_.grow(t.bounds.max);
  }
  order_.reserve(tiles_.size());
  counts_.reserve(tiles_.size());
  offsets_.reserve(tiles_.size());
}

void GpuScene::set_vehicles(const std::vector<world::VehicleSnapshot>& vehicles, int skip_id,
                            const std::vector<Frustum>& passes,
                            const std::vector<Eigen::Vector3d>& eyes) {
  candidates_.clear();
  spheres_.clear();
  for (const world::VehicleSnapshot& v : vehicles) {
    if (v.id == skip_id) continue;
    VehicleInstance inst;
    inst.position[0] = static_cast<float>(v.pose.position.x);
    inst.position[1] = static_cast<float>(v.pose.position.y);
    inst.position[2] = static_cast<float>(v.pose.position.z);
    inst.position[3] = v.braking ? 1.0f : 0.0f;
    // Snapshot quaternions are (w, x, y, z); GLSL takes (x, y, z, w).
    const auto& q = v.pose.rotation;
    double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (norm < 1e-12) norm = 1.0;
    inst.rotation[0] = static_cast<float>(q[1] / norm);
    inst.rotation[1] = static_cast<float>(q[2] / norm);
    inst.rotation[2] = static_cast<float>(q[3] / norm);
    inst.rotation[3] = static_cast<float>(q[0] / norm);
    inst.scale[0] = static_cast<float>(v.dimensions.length) / kCarReferenceSize[0];
    inst.scale[1] = static_cast<float>(v.dimensions.width) / kCarReferenceSize[1];
    inst.scale[2] = static_cast<float>(v.dimensions.height) / kCarReferenceSize[2];
    inst.scale[3] = 1.0f;
    inst.color[0] = v.color[0];
    inst.color[1] = v.color[1];
    inst.color[2] = v.color[2];
    inst.color[3] = 255;
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(&inst);
    candidates_.insert(candidates_.end(), bytes, bytes + sizeof inst);
    const double radius = 0.5 * std::sqrt(v.dimensions.length * v.dimensions.length +
                                          v.dimensions.width * v.dimensions.width +
                                          v.dimensions.height * v.dimensions.height);
    // The sphere around the body, wherever the pose tilts it.
    spheres_.push_back({v.pose.position.x, v.pose.position.y,
                        v.pose.position.z + 0.5 * v.dimensions.height, radius + 0.5});
  }
  instance_bytes_.clear();
  pass_instances_.clear();
  const auto append = [this](std::size_t i) {
    const auto* src = candidates_.data() + i * sizeof(VehicleInstance);
    instance_bytes_.insert(instance_bytes_.end(), src, src + sizeof(VehicleInstance));
  };
  for (std::size_t p = 0; p < passes.size(); ++p) {
    PassInstances pass;
    pass.first = instance_bytes_.size() / sizeof(VehicleInstance);
    // Near ones first (whole cars), then far ones.
    far_.clear();
    for (std::size_t i = 0; i < spheres_.size(); ++i) {
      const auto& [x, y, z, r] = spheres_[i];
      if (!passes[p].intersects_sphere({x, y, z}, r)) continue;
      const double dx = x - eyes[p].x(), dy = y - eyes[p].y();
      const double reach = detail_range_m_ + r;
      if (dx * dx + dy * dy <= reach * reach) {
        append(i);
        ++pass.near;
      } else {
        far_.push_back(i);
      }
    }
    for (const std::size_t i : far_) append(i);
    pass.far = static_cast<GLsizei>(far_.size());
    pass_instances_.push_back(pass);
  }
  glBindBuffer(GL_ARRAY_BUFFER, instance_vbo_.get());
  glBufferData(GL_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(
                   std::max<std::size_t>(instance_bytes_.size(), sizeof(VehicleInstance))),
               nullptr, GL_STREAM_DRAW);
  if (!instance_bytes_.empty()) {
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(instance_bytes_.size()),
                    instance_bytes_.data());
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

int GpuScene::cull_tiles(const Frustum& frustum, const Eigen::Vector3d& eye) {
  order_.clear();
  for (std::size_t i = 0; i < tiles_.size(); ++i) {
    const TileRange& t = tiles_[i];
    if (!frustum.intersects(t.bounds)) continue;
    const double dx = 0.5 * double(t.bounds.min[0] + t.bounds.max[0]) - eye.x();
    const double dy = 0.5 * double(t.bounds.min[1] + t.bounds.max[1]) - eye.y();
    // Ground distance from the eye to the nearest point of the tile's box.
    const double gx =
        std::max({double(t.bounds.min[0]) - eye.x(), 0.0, eye.x() - double(t.bounds.max[0])});
    const double gy =
        std::max({double(t.bounds.min[1]) - eye.y(), 0.0, eye.y() - double(t.bounds.max[1])});
    order_.push_back(
        {dx * dx + dy * dy, i, gx * gx + gy * gy <= detail_range_m_ * detail_range_m_});
  }
  std::sort(order_.begin(), order_.end());
  return static_cast<int>(order_.size());
}

std::size_t GpuScene::draw_tiles(Part part) {
  counts_.clear();
  offsets_.clear();
  std::size_t indices = 0;
  for (const Culled& c : order_) {
    const TileRange& t = tiles_[c.tile];
    std::uint32_t first = t.first, count = 0;
    switch (part) {
      case Part::kCasters:
        count = t.casters;
        break;
      case Part::kStructures:
        count = c.detailed ? t.solids : t.coarse;
        break;
      case Part::kSidewalks:
        first += t.solids;
        count = t.sidewalks;
        break;
      case Part::kFlat: {
        const std::uint32_t skip = c.detailed ? 0 : t.paint;
        first += t.solids + t.sidewalks + skip;
        count = t.total - t.solids - t.sidewalks - skip;
        break;
      }
    }
    if (count == 0) continue;
    indices += count;
    counts_.push_back(static_cast<GLsizei>(count));
    offsets_.push_back(reinterpret_cast<const void*>(std::size_t{first} * sizeof(std::uint32_t)));
  }
  if (counts_.empty()) return 0;
  glBindVertexArray(static_vao_.get());
  glMultiDrawElements(GL_TRIANGLES, counts_.data(), GL_UNSIGNED_INT, offsets_.data(),
                      static_cast<GLsizei>(counts_.size()));
  return indices / 3;
}

void GpuScene::draw_signs() const {
  if (sign_indices_ == 0) return;
  glBindVertexArray(sign_vao_.get());
  glDrawElements(GL_TRIANGLES, sign_indices_, GL_UNSIGNED_INT, nullptr);
}

std::size_t GpuScene::draw_vehicles(std::size_t pass) const {
  const PassInstances& p = pass_instances_[pass];
  std::size_t triangles = 0;
  glBindVertexArray(car_vao_.get());
  const std::pair<GLsizei, GLsizei> draws[2] = {{p.near, car_indices_},
                                                {p.far, distant_car_indices_}};
  std::size_t first = p.first;
  for (const auto& [count, indices] : draws) {
    if (count > 0) {
      // OpenGL 3.3 has no base instance: the range is selected by the attribute offsets.
      glBindBuffer(GL_ARRAY_BUFFER, instance_vbo_.get());
      set_instance_attributes(first * sizeof(VehicleInstance));
      glBindBuffer(GL_ARRAY_BUFFER, 0);
      glDrawElementsInstanced(GL_TRIANGLES, indices, GL_UNSIGNED_INT, nullptr, count);
      triangles += static_cast<std::size_t>(indices) / 3 * static_cast<std::size_t>(count);
    }
    first += static_cast<std::size_t>(count);
  }
  return triangles;
}

void GpuScene::set_vehicle_shadows(const std::vector<world::VehicleSnapshot>& vehicles, int skip_id,
                                   const std::array<float, 3>& sun_direction) {
  shadow_xyz_.clear();
  append_vehicle_shadows(vehicles, skip_id, sun_direction, shadow_xyz_);
  shadow_vertices_ = static_cast<GLsizei>(shadow_xyz_.size() / 3);
  if (shadow_vertices_ == 0) return;
  glBindBuffer(GL_ARRAY_BUFFER, car_shadow_vbo_.get());
  // Orphaned, so frames still being drawn keep their copy.
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(shadow_xyz_.size() * sizeof(float)),
               shadow_xyz_.data(), GL_STREAM_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

std::size_t GpuScene::draw_vehicle_shadows() const {
  if (shadow_vertices_ == 0) return 0;
  glBindVertexArray(car_shadow_vao_.get());
  glDrawArrays(GL_TRIANGLES, 0, shadow_vertices_);
  return static_cast<std::size_t>(shadow_vertices_) / 3;
}

void GpuScene::bind_textures() const {
  glActiveTexture(GL_TEXTURE0 + kAtlasUnit);
  glBindTexture(GL_TEXTURE_2D, atlas_.get());
  glActiveTexture(GL_TEXTURE0 + kNoiseUnit);
  glBindTexture(GL_TEXTURE_2D, noise_.get());
  glActiveTexture(GL_TEXTURE0);
}

}  // namespace e2e::render
