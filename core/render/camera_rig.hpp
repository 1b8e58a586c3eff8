#pragma once
// Cameras mounted on a vehicle, their poses in the world and the projection a renderer uses, so
// that tests and data tools can tell where a world point lands in an image.
//
// Frames. A camera's mount is given in the vehicle's body frame: x forward, y left, z up (right-
// handed, like the map; CARLA's y points right, so the paper's left camera at CARLA y = -1 is
// y = +1 here), from the vehicle's reference point (WorldSnapshot: the bounding-box centre on the
// ground). A camera looks along its own +x with +z up; yaw turns it left, pitch up, roll about its
// view axis.
//
// Pixels. An image is width x height, row 0 at the top. Continuous pixel coordinates put pixel
// (col, row) on [col, col + 1) x [row, row + 1); the principal point is the image centre and pixels
// are square, so the vertical field of view follows from the horizontal one and the aspect ratio.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/world/world_snapshot.hpp"

namespace e2e::render {

struct CameraSpec {
  std::string name = "center";
  double x = 2.0, y = 0.0, z = 1.4;                       // mount, body frame (m)
  double yaw_deg = 0.0, pitch_deg = 0.0, roll_deg = 0.0;  // mount rotation
  double fov_deg = 90.0;                                  // horizontal
  int width = 300, height = 180;
  // Depth range. The last quarter before far_m fades into the haze; beyond it nothing is drawn.
  double near_m = 0.25, far_m = 160.0;
  bool operator==(const CameraSpec&) const = default;
};

// The paper's rig: left, centre and right cameras 2.0 m forward, 1.4 m up, 1 m apart, looking
// straight ahead, 90 degrees, 300 x 180.
std::vector<CameraSpec> paper_camera_rig();

// A camera for people: behind and above the vehicle, looking down at it.
CameraSpec chase_camera(int width = 640, int height = 360);

// Error(kInvalidArg) naming the camera and field when a spec cannot be rendered (size outside
// 1..4096, fov outside (1, 170) degrees, near/far not 0 < near < far).
void check_camera(const CameraSpec& camera);

// A camera placed in the world for one frame.
struct CameraView {
  Eigen::Vector3d position;  // world
  Eigen::Matrix3d axes;      // columns: the camera's forward, left and up in world coordinates
  double fx = 0, fy = 0;     // focal lengths in pixels
  int width = 0, height = 0;
  double near_m = 0, far_m = 0;

  // OpenGL matrices: world -> eye (eye looks down -z, +y up) and eye -> clip.
  Eigen::Matrix4d view() const;
  Eigen::Matrix4d projection() const;
  Eigen::Matrix4d view_projection() const { return projection() * view(); }

  // Continuous pixel coordinates (col, row) of a world point; nullopt when it lies behind the
  // near plane. Points outside the image give coordinates outside [0, width) x [0, height).
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& world) const;
};

// The rotation of a snapshot pose's quaternion (w, x, y, z); normalised first.
Eigen::Matrix3d rotation_of(const world::Pose& pose);

CameraView place_camera(const CameraSpec& camera, const world::Pose& vehicle);

}  // namespace e2e::render
