#pragma once
// A rectangle in the ground plane (a vehicle's footprint) and the separating-axis overlap test.
#include <cmath>

namespace e2e::world {

struct OrientedBox {
  double x = 0, y = 0, yaw = 0;
  double half_length = 0, half_width = 0;
};

inline bool boxes_overlap(const OrientedBox& a, const OrientedBox& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double ra = std::hypot(a.half_length, a.half_width);
  const double rb = std::hypot(b.half_length, b.half_width);
  if (dx * dx + dy * dy > (ra + rb) * (ra + rb)) return false;
  const OrientedBox* boxes[2] = {&a, &b};
  for (const OrientedBox* owner : boxes) {
    for (int axis = 0; axis < 2; ++axis) {
      const double ang = owner->yaw + (axis == 0 ? 0.0 : 1.5707963267948966);
      const double nx = std::cos(ang), ny = std::sin(ang);
      double extent = 0;
      for (const OrientedBox* box : boxes) {
        const double c = std::cos(box->yaw), s = std::sin(box->yaw);
        extent += box->half_length * std::abs(c * nx + s * ny) +
                  box->half_width * std::abs(-s * nx + c * ny);
      }
      if (std::abs(dx * nx + dy * ny) > extent) return false;
    }
  }
  return true;
}

}  // namespace e2e::world
