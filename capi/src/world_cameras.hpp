#pragma once
// The cameras of one e2e_world: a renderer for the town of the current episode (rebuilt only when
// the town or the camera settings change), the episode's weather, the frames in flight and an
// optional pose that pictures show the ego at. Part of the handle, so used from one thread at a
// time like the world.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "core/render/renderer.hpp"
#include "core/world/world.hpp"
#include "core/world/world_snapshot.hpp"

namespace e2e::capi {

struct CameraSettings {
  int count = 0;  // 0, 1 or 3
  int width = 300, height = 180;
  double fov_deg = 90.0;
  int egl_device = -1;
  bool operator==(const CameraSettings&) const = default;
};

// kInvalidArg naming the params field for settings a renderer cannot take.
void check_camera_settings(const CameraSettings& s);

class WorldCameras {
 public:
  // After a reset: makes the renderer match the world's town and `settings` (kRender when no EGL
  // context can be made), drops frames in flight, takes the episode's weather, clears the pose.
  void sync(const world::World& world, const CameraSettings& settings);
  // Frees the renderer (a reset to no cameras).
  void clear();

  bool enabled() const { return renderer_ != nullptr; }
  int count() const { return settings_.count; }
  int width() const { return settings_.width; }
  int height() const { return settings_.height; }
  std::size_t frame_bytes() const;
  int frames_in_flight() const;
  const std::string& device() const;

  // `scratch` is the handle's snapshot, refilled here.
  void begin(const world::World& world, world::WorldSnapshot& scratch);
  void finish(std::span<std::uint8_t> frame);
  // begin + finish, for a frame wanted now.
  void render(const world::World& world, world::WorldSnapshot& scratch,
              std::span<std::uint8_t> frame);
  void chase(const world::World& world, world::WorldSnapshot& scratch, int width, int height,
             std::span<std::uint8_t> image);

  void set_pose(double x, double y, double yaw);
  void clear_pose() { pose_.reset(); }

 private:
  void require_enabled() const;
  void take_snapshot(const world::World& world, world::WorldSnapshot& scratch) const;

  struct Pose2 {
    double x, y, yaw;
  };
  CameraSettings settings_;
  const map::RoadNetwork* town_ = nullptr;  // the renderer's town, owned by the World
  std::unique_ptr<render::Renderer> renderer_;
  std::optional<Pose2> pose_;
  std::vector<std::uint8_t> drain_;  // where dropped frames are finished
};

}  // namespace e2e::capi
