#include "core/render/shadow_map.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "core/base/error.hpp"

namespace e2e::render {

namespace {

// Depth along the sun is mapped over at least this range (more when the town needs it), and a
// surface is lit when it lies less than kDepthBiasM behind the nearest caster: texels of about a
// tenth of a metre seen at grazing angles would otherwise shadow the faces they were drawn from.
constexpr double kMinDepthRangeM = 600.0;
constexpr double kDepthBiasM = 0.9;

}  // namespace

ShadowMap::ShadowMap(int size)
    : size_(size), depth_(make_texture()), framebuffer_(make_framebuffer()) {
  glBindTexture(GL_TEXTURE_2D, depth_.get());
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, size, size, 0, GL_DEPTH_COMPONENT,
               GL_UNSIGNED_INT, nullptr);
  // Linear: four comparisons blended, soft edges instead of stairs.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  // Outside the map everything is lit: the map's edge texels (a metre beyond the casters) keep the
  // cleared depth 1, which passes every comparison of a depth clamped to 1 (the shaders clamp).
  // Edge clamping is llvmpipe's cheaper path than a border colour.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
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

Eigen::Matrix4d ShadowMap::light_view_projection(const std::array<float, 3>& sun, const Aabb& box) {
  const Eigen::Vector3d back = Eigen::Vector3f(sun[0], sun[1], sun[2]).cast<double>().normalized();
  // The map's up is world z unless the sun stands (nearly) overhead.
  const Eigen::Vector3d up_hint =
      std::abs(back.z()) < 0.99 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d right = up_hint.cross(back).normalized();
  const Eigen::Vector3d up = back.cross(right);
  // The box's corners in the light's frame (origin at the world's).
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d p =
        Eigen::Vector3f((c & 1) ? box.max[0] : box.min[0], (c & 2) ? box.max[1] : box.min[1],
                        (c & 4) ? box.max[2] : box.min[2])
            .cast<double>();
    const Eigen::Vector3d l(right.dot(p), up.dot(p), back.dot(p));
    lo = lo.cwiseMin(l);
    hi = hi.cwiseMax(l);
  }
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  const Eigen::Vector3d half = (0.5 * (hi - lo)).cwiseMax(Eigen::Vector3d::Constant(0.5)) +
                               Eigen::Vector3d::Constant(1.0);  // a metre's margin
  const double depth_half = std::max(half.z(), 0.5 * kMinDepthRangeM);
  // Light-frame x, y to [-1, 1]; depth: nearest to the sun (largest back.p) to -1.
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.row(0).head<3>() = right.transpose() / half.x();
  m(0, 3) = -centre.x() / half.x();
  m.row(1).head<3>() = up.transpose() / half.y();
  m(1, 3) = -centre.y() / half.y();
  m.row(2).head<3>() = -back.transpose() / depth_half;
  m(2, 3) = centre.z() / depth_half;
  return m;
}

Eigen::Matrix4d ShadowMap::texture_matrix(const Eigen::Matrix4d& light_view_projection) {
  Eigen::Matrix4d bias = Eigen::Matrix4d::Identity();
  bias.topLeftCorner<3, 3>() *= 0.5;
  bias.topRightCorner<3, 1>().setConstant(0.5);
  // The depth bias in metres: clip z spans 2 / row 2's scale metres, texture depth 1.
  const double metres_per_unit = 1.0 / light_view_projection.row(2).head<3>().norm() * 2.0;
  bias(2, 3) -= kDepthBiasM / metres_per_unit;
  return bias * light_view_projection;
}

int shadow_map_size_for(const Aabb& box, double texel_m, int max_size) {
  if (box.empty() || texel_m <= 0) return std::max(1, std::min(max_size, 64));
  const double diagonal =
      std::hypot(double(box.max[0] - box.min[0]), double(box.max[1] - box.min[1]));
  const double wanted = std::ceil((diagonal + 2.0) / texel_m);
  return static_cast<int>(std::clamp(wanted, 64.0, static_cast<double>(std::max(1, max_size))));
}

void ShadowMap::bind_for_writing() const {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
}

}  // namespace e2e::render
