#pragma once
// The sun's shadow map of the town's static solids: one orthographic depth view along the sun over
// the whole town, drawn once per sun direction (a weather change) rather than every frame. On a
// software rasteriser a per-frame shadow pass is a second scene per frame, and llvmpipe holds two
// per context, so the cameras' pass would wait for the previous frame; it also cost about a tenth
// of a frame's rasterising. Vehicles, which move, cast their shadows separately (see
// vehicle_shadows.hpp) and receive the town's from this map.
#include <Eigen/Core>
#include <array>

#include "core/render/gl_objects.hpp"
#include "core/render/tiled_mesh.hpp"

namespace e2e::render {

class ShadowMap {
 public:
  ShadowMap() = default;
  // `size` texels square. Error(kRender) when incomplete.
  explicit ShadowMap(int size);

  // The sun's view-projection (world -> clip of the shadow pass) that holds all of `box`.
  static Eigen::Matrix4d light_view_projection(const std::array<float, 3>& sun_direction,
                                               const Aabb& box);
  // The same mapped to texture space [0, 1]^3 for the shaders' lookups, with the depth bias that
  // keeps lit faces from shadowing themselves.
  static Eigen::Matrix4d texture_matrix(const Eigen::Matrix4d& light_view_projection);

  void bind_for_writing() const;
  GLuint texture() const { return depth_.get(); }
  int size() const { return size_; }

 private:
  int size_ = 0;
  GlTexture depth_;
  GlFramebuffer framebuffer_;
};

// The side of a town's shadow map: `texel_m` metres per texel over the box's ground diagonal (the
// widest the sun's view of it can be), at most `max_size`.
int shadow_map_size_for(const Aabb& box, double texel_m, int max_size);

}  // namespace e2e::render
