#include "core/render/vehicle_shadows.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace e2e::render {
namespace {

world::VehicleSnapshot car_at(int id, double x, double y, double yaw) {
  world::VehicleSnapshot v;
  v.id = id;
  v.pose.position = {x, y, 0.0};
  v.pose.yaw = yaw;
  v.pose.rotation = {std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)};
  return v;
}

// Signed areas of the triangles and the centroid of all of them, weighted by area.
struct Shape {
  double area = 0, cx = 0, cy = 0, min_area = 1e9;
};
Shape shape_of(const std::vector<float>& xyz) {
  Shape s;
  for (std::size_t i = 0; i + 8 < xyz.size(); i += 9) {
    auto at = [&](std::size_t j) { return static_cast<double>(xyz[j]); };
    const double ax = at(i), ay = at(i + 1), bx = at(i + 3), by = at(i + 4), cx = at(i + 6),
                 cy = at(i + 7);
    const double a = 0.5 * ((bx - ax) * (cy - ay) - (by - ay) * (cx - ax));
    s.area += a;
    s.min_area = std::min(s.min_area, a);
    s.cx += a * (ax + bx + cx) / 3;
    s.cy += a * (ay + by + cy) / 3;
  }
  if (s.area > 0) s.cx /= s.area, s.cy /= s.area;
  return s;
}

TEST(VehicleShadows, OneConvexPolygonPerCarStretchedAwayFromTheSun) {
  // A sun 45 degrees up in the east: the shadow reaches west by each corner's height.
  const std::array<float, 3> sun{static_cast<float>(std::sqrt(0.5)), 0.0f,
                                 static_cast<float>(std::sqrt(0.5))};
  std::vector<float> xyz;
  append_vehicle_shadows({car_at(1, 10, 5, 0)}, -1, sun, xyz);
  ASSERT_EQ(xyz.size() % 9, 0u);
  ASSERT_GT(xyz.size(), 0u);
  const Shape s = shape_of(xyz);
  EXPECT_GT(s.min_area, 0);  // counter-clockwise from above, none degenerate
  // At least the footprint (4.6 x 1.9 m), plus the roof's shadow 1.5 m west: about 4.6 x 1.9 +
  // a band of up to 1.5 m on the west side.
  EXPECT_GT(s.area, 4.6 * 1.9);
  EXPECT_LT(s.area, 4.6 * 1.9 + 1.9 * 1.5 + 1.0);
  EXPECT_LT(s.cx, 10.0);  // shifted west
  EXPECT_NEAR(s.cy, 5.0, 0.05);
  for (std::size_t i = 2; i < xyz.size(); i += 3) EXPECT_NEAR(xyz[i], 0.02, 1e-6);
}

TEST(VehicleShadows, SkipsTheCarriedVehicleAndNightAndOverheadSun) {
  std::vector<float> xyz;
  const std::array<float, 3> low{1.0f, 0.0f, 0.2f};
  append_vehicle_shadows({car_at(0, 0, 0, 1.0), car_at(2, 20, 0, 1.0)}, 0, low, xyz);
  const std::size_t one = xyz.size();
  EXPECT_GT(one, 0u);
  xyz.clear();
  append_vehicle_shadows({car_at(0, 0, 0, 1.0), car_at(2, 20, 0, 1.0)}, -1, low, xyz);
  EXPECT_EQ(xyz.size(), 2 * one);  // both, the same hull shape
  xyz.clear();
  append_vehicle_shadows({car_at(2, 20, 0, 1.0)}, -1, {1.0f, 0.0f, -0.1f}, xyz);
  EXPECT_TRUE(xyz.empty());  // the sun under the horizon
  // A grazing sun: the shadow is cut at kMaxShadowLengthRatio heights.
  xyz.clear();
  append_vehicle_shadows({car_at(2, 0, 0, 0)}, -1, {1.0f, 0.0f, 0.01f}, xyz);
  for (std::size_t i = 0; i < xyz.size(); i += 3) {
    EXPECT_GE(xyz[i], -2.3 - kMaxShadowLengthRatio * 1.5 - 1e-3);
  }
  // Straight overhead: just the footprint.
  xyz.clear();
  append_vehicle_shadows({car_at(2, 0, 0, 0)}, -1, {0.0f, 0.0f, 1.0f}, xyz);
  EXPECT_NEAR(shape_of(xyz).area, 4.6 * 1.9, 1e-3);
}

}  // namespace
}  // namespace e2e::render
