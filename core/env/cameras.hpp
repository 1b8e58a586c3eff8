#pragma once
// A world's cameras: a renderer for the town of the current episode (rebuilt only when the town or
// the camera settings change), the episode's weather, the frames in flight and an optional pose
// that pictures show the ego at. The one pairing of a world with a renderer: the environment, the
// data collector and the evaluation's model agent all render through it. Used from one thread at a
// time, like the world.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/render/camera_rig.hpp"
#include "core/render/renderer.hpp"
#include "core/world/world.hpp"
#include "core/world/world_snapshot.hpp"

namespace e2e::env {

struct CameraSettings {
  std::vector<render::CameraSpec> rig;  // empty: no cameras
  int egl_device = -1;                  // -1: automatic (E2E_EGL_DEVICE, then every device)
  int shadow_map_size = -1;             // -1: the renderer's default; 0: no shadows
  bool operator==(const CameraSettings&) const = default;
};

// The paper's rig (count 3: left, centre, right) or its centre camera (count 1), each width x
// height with a horizontal field of view of fov_deg; count 0 is no cameras. kInvalidArg for another
// count.
CameraSettings paper_cameras(int count, int width = 300, int height = 180, double fov_deg = 90.0);

class Cameras {
 public:
  // After a reset: makes the renderer match the world's town and `settings` (kInvalidArg for a
  // camera that cannot be rendered, kRender when no EGL context can be made), drops frames in
  // flight, takes the episode's weather, clears the pose.
  void sync(const world::World& world, const CameraSettings& settings);
  // Frees the renderer (no cameras).
  void clear();

  bool enabled() const { return renderer_ != nullptr; }
  int count() const { return static_cast<int>(settings_.rig.size()); }
  const std::vector<render::CameraSpec>& rig() const { return settings_.rig; }
  // Of the first camera (0 without cameras); a frame is the cameras' images one after another.
  int width() const;
  int height() const;
  std::size_t image_bytes(std::size_t camera) const;
  std::size_t frame_bytes() const;
  int frames_in_flight() const;
  const std::string& device() const;

  // Begins a frame of the world as it is now (kBadState with kMaxFramesInFlight in flight);
  // finish() reads the oldest frame in flight back into `frame` (frame_bytes(), the cameras'
  // images one after another); render() is both, for a frame wanted now.
  void begin(const world::World& world);
  void finish(std::span<std::uint8_t> frame);
  void render(const world::World& world, std::span<std::uint8_t> frame);
  // A picture for people from behind the ego (render::chase_camera), width x height x 3.
  void chase(const world::World& world, int width, int height, std::span<std::uint8_t> image);

  // Pictures show the ego at this pose instead of its own (kInvalidArg unless finite).
  void set_pose(double x, double y, double yaw);
  void clear_pose() { pose_.reset(); }

 private:
  void require_enabled() const;
  void take_snapshot(const world::World& world);

  struct Pose2 {
    double x, y, yaw;
  };
  CameraSettings settings_;
  // The town the renderer was built for: the world's network and its name (an address alone could
  // be reused by another town after a reset).
  const map::RoadNetwork* town_ = nullptr;
  std::string town_name_;
  std::unique_ptr<render::Renderer> renderer_;
  std::optional<Pose2> pose_;
  world::WorldSnapshot snapshot_;
  std::vector<std::uint8_t> drain_;  // where dropped frames are finished
};

}  // namespace e2e::env
