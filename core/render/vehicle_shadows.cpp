#include "core/render/vehicle_shadows.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/render/camera_rig.hpp"
#include "core/render/car_mesh_builder.hpp"

namespace e2e::render {

namespace {

// The car model's silhouette (car_mesh_builder.cpp) as two boxes in its reference frame, metres:
// the body from the ground (wheels) to the belt line, the cabin's roof.
struct Corner {
  double x, y, z;
};
constexpr std::array<Corner, 12> kSilhouette = {{
    {-2.30, -0.95, 0.0},
    {2.30, -0.95, 0.0},
    {2.30, 0.95, 0.0},
    {-2.30, 0.95, 0.0},
    {-2.30, -0.95, 0.92},
    {2.30, -0.95, 0.92},
    {2.30, 0.95, 0.92},
    {-2.30, 0.95, 0.92},
    {-1.28, -0.80, 1.47},
    {-0.05, -0.80, 1.47},
    {-0.05, 0.80, 1.47},
    {-1.28, 0.80, 1.47},
}};

// Lifted off the ground so that the road beneath does not hide it.
constexpr double kLiftM = 0.02;

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

// Andrew's monotone chain: the hull counter-clockwise, without collinear points.
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k > 1 ? k - 1 : k);
  return h;
}

}  // namespace

void append_vehicle_shadows(const std::vector<world::VehicleSnapshot>& vehicles, int skip_id,
                            const std::array<float, 3>& sun_direction, std::vector<float>& xyz) {
  Eigen::Vector3d sun{static_cast<double>(sun_direction[0]), static_cast<double>(sun_direction[1]),
                      static_cast<double>(sun_direction[2])};
  if (!(sun.norm() > 0)) return;
  sun.normalize();
  if (sun.z() <= 1e-3) return;
  std::vector<Eigen::Vector2d> points;
  for (const world::VehicleSnapshot& v : vehicles) {
    if (v.id == skip_id) continue;
    const Eigen::Matrix3d body = rotation_of(v.pose);
    const Eigen::Vector3d origin(v.pose.position.x, v.pose.position.y, v.pose.position.z);
    const double sx = v.dimensions.length / double(kCarReferenceSize[0]);
    const double sy = v.dimensions.width / double(kCarReferenceSize[1]);
    const double sz = v.dimensions.height / double(kCarReferenceSize[2]);
    const double max_run = kMaxShadowLengthRatio * std::max(v.dimensions.height, 0.1);
    points.clear();
    for (const Corner& c : kSilhouette) {
      const Eigen::Vector3d p = origin + body * Eigen::Vector3d(c.x * sx, c.y * sy, c.z * sz);
      // Along the sun down to the ground plane of the car.
      const double up = std::max(0.0, p.z() - origin.z());
      const Eigen::Vector2d run = -sun.head<2>() * (up / sun.z());
      const double len = run.norm();
      points.emplace_back(p.head<2>() + (len > max_run ? run * (max_run / len) : run));
    }
    const std::vector<Eigen::Vector2d> hull = convex_hull(points);
    const double z = origin.z() + kLiftM;
    for (std::size_t i = 1; i + 1 < hull.size(); ++i) {
      for (const Eigen::Vector2d* q : {&hull[0], &hull[i], &hull[i + 1]}) {
        xyz.push_back(static_cast<float>(q->x()));
        xyz.push_back(static_cast<float>(q->y()));
        xyz.push_back(static_cast<float>(z));
      }
    }
  }
}

}  // namespace e2e::render
