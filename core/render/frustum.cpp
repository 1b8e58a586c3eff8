#include "core/render/frustum.hpp"

namespace e2e::render {

Frustum::Frustum(const Eigen::Matrix4d& m) {
  // Clip space -w <= x, y, z <= w gives each plane as a sum or difference of matrix rows.
  for (int axis = 0; axis < 3; ++axis) {
    planes_[static_cast<std::size_t>(2 * axis)] = (m.row(3) + m.row(axis)).transpose();
    planes_[static_cast<std::size_t>(2 * axis + 1)] = (m.row(3) - m.row(axis)).transpose();
  }
}

bool Frustum::intersects(const Aabb& box) const {
  if (box.empty()) return false;
  for (const Eigen::Vector4d& p : planes_) {
    // The box corner furthest along the plane's normal.
    const double x = static_cast<double>(p.x() >= 0 ? box.max[0] : box.min[0]);
    const double y = static_cast<double>(p.y() >= 0 ? box.max[1] : box.min[1]);
    const double z = static_cast<double>(p.z() >= 0 ? box.max[2] : box.min[2]);
    if (p.x() * x + p.y() * y + p.z() * z + p.w() < 0) return false;
  }
  return true;
}

bool Frustum::intersects_sphere(const Eigen::Vector3d& c, double radius) const {
  for (const Eigen::Vector4d& p : planes_) {
    const double n = p.head<3>().norm();
    if (p.head<3>().dot(c) + p.w() < -radius * n) return false;
  }
  return true;
}

}  // namespace e2e::render
