#include "core/render/shadow_map.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "core/base/error.hpp"

namespace e2e::render {

namespace {

// The light looks at the focus from this far along the sun; the depth range covers towers
// behind and in front of the focus even for a low sun.
constexpr double kEyeDistanceM = 300.0;
constexpr double kDepthRangeM = 600.0;

}  // namespace

ShadowMap::ShadowMap(int size, double extent_m)
    : size_(size), extent_m_(extent_m), depth_(make_texture()), framebuffer_(make_framebuffer()) {
  glBindTexture(GL_TEXTURE_2D, depth_.get());
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, size, size, 0, GL_DEPTH_COMPONENT,
               GL_UNSIGNED_INT, nullptr);
  // One comparison per lookup: linear filtering would cost the rasteriser four.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  // Outside the map everything is lit: the border depth 1 passes every comparison.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  const float border[4] = {1, 1, 1, 1};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glBindTexture(GL_TEXTURE_2D, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_.get(), 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    fail(ErrorCode::kRender, "shadow map framebuffer " + std::to_string(size) +
                                 " is incomplete (status " + std::to_string(status) + ")");
  }
}

Eigen::Matrix4d ShadowMap::light_view_projection(const std::array<float, 3>& sun,
                                                 const Eigen::Vector3d& focus) const {
  const Eigen::Vector3d back = Eigen::Vector3d(sun[0], sun[1], sun[2]).normalized();
  // The map's up is world z unless the sun stands (nearly) overhead.
  const Eigen::Vector3d up_hint =
      std::abs(back.z()) < 0.99 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d right = up_hint.cross(back).normalized();
  const Eigen::Vector3d up = back.cross(right);
  // Snap the focus to texel steps across the map.
  const double texel = extent_m_ / size_;
  Eigen::Vector3d snapped = focus;
  const double r = std::round(right.dot(focus) / texel) * texel - right.dot(focus);
  const double u = std::round(up.dot(focus) / texel) * texel - up.dot(focus);
  snapped += r * right + u * up;
  const Eigen::Vector3d eye = snapped + kEyeDistanceM * back;
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.row(0).head<3>() = right.transpose();
  view.row(1).head<3>() = up.transpose();
  view.row(2).head<3>() = back.transpose();
  view(0, 3) = -right.dot(eye);
  view(1, 3) = -up.dot(eye);
  view(2, 3) = -back.dot(eye);
  const double half = 0.5 * extent_m_;
  Eigen::Matrix4d ortho = Eigen::Matrix4d::Identity();
  ortho(0, 0) = 1.0 / half;
  ortho(1, 1) = 1.0 / half;
  // Eye-space z from -0 (at the eye) to -kDepthRangeM maps to [-1, 1].
  ortho(2, 2) = -2.0 / kDepthRangeM;
  ortho(2, 3) = -1.0;
  return ortho * view;
}

Eigen::Matrix4d ShadowMap::texture_matrix(const Eigen::Matrix4d& light_view_projection) {
  Eigen::Matrix4d bias = Eigen::Matrix4d::Identity();
  bias.topLeftCorner<3, 3>() *= 0.5;
  bias.topRightCorner<3, 1>().setConstant(0.5);
  return bias * light_view_projection;
}

void ShadowMap::bind_for_writing() const {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
}

}  // namespace e2e::render
