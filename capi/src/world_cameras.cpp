#include "capi/src/world_cameras.hpp"

#include <array>
#include <cmath>
#include <string>

#include "core/base/error.hpp"
#include "core/render/camera_rig.hpp"

namespace e2e::capi {
namespace {

constexpr int kMaxCameras = 3;

std::vector<render::CameraSpec> rig_of(const CameraSettings& s) {
  std::vector<render::CameraSpec> rig = render::paper_camera_rig();
  if (s.count == 1) {
    std::erase_if(rig, [](const render::CameraSpec& c) { return c.name != "center"; });
  }
  for (render::CameraSpec& c : rig) {
    c.width = s.width;
    c.height = s.height;
    c.fov_deg = s.fov_deg;
  }
  return rig;
}

}  // namespace

void check_camera_settings(const CameraSettings& s) {
  require(s.count == 0 || s.count == 1 || s.count == kMaxCameras,
          "params.cameras must be 0 (none), 1 (centre) or 3 (left, centre, right), got " +
              std::to_string(s.count));
  if (s.count == 0) return;
  require(s.width >= 1 && s.width <= 4096 && s.height >= 1 && s.height <= 4096,
          "params.camera_width and camera_height must be in 1..4096, got " +
              std::to_string(s.width) + " x " + std::to_string(s.height));
  require(std::isfinite(s.fov_deg) && s.fov_deg > 1 && s.fov_deg < 170,
          "params.camera_fov_deg must be in (1, 170), got " + std::to_string(s.fov_deg));
  require(s.egl_device >= -1, "params.egl_device must be -1 (automatic) or a device index, got " +
                                  std::to_string(s.egl_device));
}

void WorldCameras::sync(const world::World& world, const CameraSettings& settings) {
  check_camera_settings(settings);
  if (settings.count == 0) {
    clear();
    return;
  }
  if (!renderer_ || town_ != &world.network() || !(settings == settings_)) {
    clear();
    render::RendererOptions options;
    options.cameras = rig_of(settings);
    options.egl.device = settings.egl_device;
    renderer_ = std::make_unique<render::Renderer>(world.network(), world.scene(), options);
    town_ = &world.network();
    settings_ = settings;
    drain_.assign(frame_bytes(), 0);
  }
  while (renderer_->frames_in_flight() > 0) finish(drain_);
  renderer_->set_weather(world.weather());
  pose_.reset();
}

void WorldCameras::clear() {
  renderer_.reset();
  town_ = nullptr;
  settings_ = {};
  drain_.clear();
  pose_.reset();
}

std::size_t WorldCameras::frame_bytes() const {
  return static_cast<std::size_t>(settings_.count) * static_cast<std::size_t>(settings_.width) *
         static_cast<std::size_t>(settings_.height) * 3;
}

int WorldCameras::frames_in_flight() const {
  return renderer_ ? renderer_->frames_in_flight() : 0;
}

const std::string& WorldCameras::device() const {
  require_enabled();
  return renderer_->device();
}

void WorldCameras::require_enabled() const {
  if (!renderer_) {
    fail(ErrorCode::kBadState,
         "the world renders no cameras: reset it with params.cameras 1 or 3 (it is 0)");
  }
}

void WorldCameras::take_snapshot(const world::World& world, world::WorldSnapshot& scratch) const {
  world.snapshot(scratch);
  if (!pose_) return;
  for (world::VehicleSnapshot& v : scratch.vehicles) {
    if (!v.ego) continue;
    v.pose.position.x = pose_->x;
    v.pose.position.y = pose_->y;
    v.pose.yaw = pose_->yaw;
    v.pose.rotation = {std::cos(pose_->yaw / 2), 0, 0, std::sin(pose_->yaw / 2)};
  }
}

void WorldCameras::begin(const world::World& world, world::WorldSnapshot& scratch) {
  require_enabled();
  if (renderer_->frames_in_flight() >= render::Renderer::kMaxFramesInFlight) {
    fail(ErrorCode::kBadState, std::to_string(render::Renderer::kMaxFramesInFlight) +
                                   " frames are in flight already: finish one first");
  }
  take_snapshot(world, scratch);
  renderer_->begin_frame(scratch);
}

void WorldCameras::finish(std::span<std::uint8_t> frame) {
  require_enabled();
  if (renderer_->frames_in_flight() == 0) {
    fail(ErrorCode::kBadState, "no frame in flight: begin one first");
  }
  const std::size_t per_camera = frame.size() / static_cast<std::size_t>(settings_.count);
  std::array<std::span<std::uint8_t>, kMaxCameras> images;
  for (int i = 0; i < settings_.count; ++i) {
    images[static_cast<std::size_t>(i)] =
        frame.subspan(static_cast<std::size_t>(i) * per_camera, per_camera);
  }
  renderer_->finish_frame(std::span(images.data(), static_cast<std::size_t>(settings_.count)));
}

void WorldCameras::render(const world::World& world, world::WorldSnapshot& scratch,
                          std::span<std::uint8_t> frame) {
  begin(world, scratch);
  finish(frame);
}

void WorldCameras::chase(const world::World& world, world::WorldSnapshot& scratch, int width,
                         int height, std::span<std::uint8_t> image) {
  require_enabled();
  take_snapshot(world, scratch);
  renderer_->render_view(render::chase_camera(width, height), scratch, image);
}

void WorldCameras::set_pose(double x, double y, double yaw) {
  require(std::isfinite(x) && std::isfinite(y) && std::isfinite(yaw),
          "the render pose must be finite, got x " + std::to_string(x) + ", y " +
              std::to_string(y) + ", yaw " + std::to_string(yaw));
  pose_ = Pose2{x, y, yaw};
}

}  // namespace e2e::capi
