#pragma once
// The six planes of a view-projection matrix, for culling tiles against a camera or the sun's
// shadow box.
#include <Eigen/Core>
#include <array>

#include "core/render/tiled_mesh.hpp"

namespace e2e::render {

class Frustum {
 public:
  explicit Frustum(const Eigen::Matrix4d& view_projection);
  // False only when the box lies wholly outside one plane (conservative).
  bool intersects(const Aabb& box) const;
  bool intersects_sphere(const Eigen::Vector3d& center, double radius) const;

 private:
  std::array<Eigen::Vector4d, 6> planes_;  // inside where dot(plane, (p, 1)) >= 0
};

}  // namespace e2e::render
