#pragma once
// One sun shadow map around the ego, re-rendered every frame: an orthographic depth view along the
// sun over a square of the town, centred ahead of the vehicle where the cameras look. The centre
// is snapped to whole texels so that shadow edges do not crawl as the car moves.
#include <Eigen/Core>
#include <array>

#include "core/render/gl_objects.hpp"

namespace e2e::render {

class ShadowMap {
 public:
  ShadowMap() = default;
  // `size` texels square covering `extent_m` metres. Error(kRender) when incomplete.
  ShadowMap(int size, double extent_m);

  // The sun's view-projection for a frame (world -> clip of the shadow pass).
  Eigen::Matrix4d light_view_projection(const std::array<float, 3>& sun_direction,
                                        const Eigen::Vector3d& focus) const;
  // The same mapped to texture space [0, 1]^3, for the shaders' lookups.
  static Eigen::Matrix4d texture_matrix(const Eigen::Matrix4d& light_view_projection);

  void bind_for_writing() const;
  GLuint texture() const { return depth_.get(); }
  int size() const { return size_; }

 private:
  int size_ = 0;
  double extent_m_ = 0;
  GlTexture depth_;
  GlFramebuffer framebuffer_;
};

}  // namespace e2e::render
