#include "core/render/camera_rig.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "core/base/error.hpp"

namespace e2e::render {

namespace {

double radians(double deg) {
  return deg * std::numbers::pi / 180.0;
}

}  // namespace

std::vector<CameraSpec> paper_camera_rig() {
  std::vector<CameraSpec> rig(3);
  rig[0].name = "left";
  rig[0].y = 1.0;
  rig[1].name = "center";
  rig[2].name = "right";
  rig[2].y = -1.0;
  return rig;
}

CameraSpec chase_camera(int width, int height) {
  CameraSpec c;
  c.name = "chase";
  c.x = -6.5;
  c.z = 3.2;
  c.pitch_deg = -12.0;
  c.fov_deg = 80.0;
  c.width = width;
  c.height = height;
  return c;
}

void check_camera(const CameraSpec& c) {
  const std::string who = "camera '" + c.name + "': ";
  require(c.width >= 1 && c.width <= 4096 && c.height >= 1 && c.height <= 4096,
          who + "width and height must be in 1..4096, got " + std::to_string(c.width) + " x " +
              std::to_string(c.height));
  require(c.fov_deg > 1.0 && c.fov_deg < 170.0,
          who + "fov_deg must be in (1, 170), got " + std::to_string(c.fov_deg));
  require(c.near_m > 0 && c.far_m > c.near_m, who + "needs 0 < near_m < far_m, got " +
                                                  std::to_string(c.near_m) + ", " +
                                                  std::to_string(c.far_m));
}

Eigen::Matrix3d rotation_of(const world::Pose& pose) {
  Eigen::Quaterniond q(pose.rotation[0], pose.rotation[1], pose.rotation[2], pose.rotation[3]);
  if (q.norm() < 1e-12) return Eigen::Matrix3d::Identity();
  return q.normalized().toRotationMatrix();
}

CameraView place_camera(const CameraSpec& camera, const world::Pose& vehicle) {
  const Eigen::Matrix3d body = rotation_of(vehicle);
  const Eigen::Vector3d origin(vehicle.position.x, vehicle.position.y, vehicle.position.z);
  // Yaw about z, then pitch about the (new) y axis (positive pitch raises +x, so the angle about
  // +y is negative), then roll about x.
  const Eigen::Matrix3d mount =
      (Eigen::AngleAxisd(radians(camera.yaw_deg), Eigen::Vector3d::UnitZ()) *
       Eigen::AngleAxisd(-radians(camera.pitch_deg), Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(radians(camera.roll_deg), Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  CameraView v;
  v.position = origin + body * Eigen::Vector3d(camera.x, camera.y, camera.z);
  v.axes = body * mount;
  v.fx = 0.5 * camera.width / std::tan(0.5 * radians(camera.fov_deg));
  v.fy = v.fx;
  v.width = camera.width;
  v.height = camera.height;
  v.near_m = camera.near_m;
  v.far_m = camera.far_m;
  return v;
}

Eigen::Matrix4d CameraView::view() const {
  // Eye axes in world coordinates: right = -left, up = up, back = -forward.
  Eigen::Matrix3d eye_to_world;
  eye_to_world.col(0) = -axes.col(1);
  eye_to_world.col(1) = axes.col(2);
  eye_to_world.col(2) = -axes.col(0);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = eye_to_world.transpose();
  m.topRightCorner<3, 1>() = -eye_to_world.transpose() * position;
  return m;
}

Eigen::Matrix4d CameraView::projection() const {
  // Pixel-exact frustum: the image spans [-w/2, w/2] x [-h/2, h/2] pixels at focal distance f.
  const double sx = 2.0 * fx / width, sy = 2.0 * fy / height;
  const double n = near_m, f = far_m;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = sx;
  p(1, 1) = sy;
  p(2, 2) = -(f + n) / (f - n);
  p(2, 3) = -2.0 * f * n / (f - n);
  p(3, 2) = -1.0;
  return p;
}

std::optional<Eigen::Vector2d> CameraView::project(const Eigen::Vector3d& world) const {
  const Eigen::Vector3d d = axes.transpose() * (world - position);  // forward, left, up
  if (d.x() < near_m) return std::nullopt;
  return Eigen::Vector2d(0.5 * width - fx * d.y() / d.x(), 0.5 * height - fy * d.z() / d.x());
}

}  // namespace e2e::render
