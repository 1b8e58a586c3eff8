#include "core/env/cameras.hpp"

#include <array>
#include <cmath>
#include <string>

#include "core/base/error.hpp"

namespace e2e::env {
namespace {

constexpr std::size_t kMaxCameras = 3;

}  // namespace

CameraSettings paper_cameras(int count, int width, int height, double fov_deg) {
  require(count == 0 || count == 1 || count == static_cast<int>(kMaxCameras),
          "cameras must be 0 (none), 1 (centre) or 3 (left, centre, right), got " +
              std::to_string(count));
  CameraSettings s;
  if (count == 0) return s;
  s.rig = render::paper_camera_rig();
  if (count == 1)
    std::erase_if(s.rig, [](const render::CameraSpec& c) { return c.name != "center"; });
  for (render::CameraSpec& c : s.rig) {
    c.width = width;
    c.height = height;
    c.fov_deg = fov_deg;
  }
  return s;
}

void Cameras::sync(const world::World& world, const CameraSettings& settings) {
  require(settings.rig.size() <= kMaxCameras, "at most " + std::to_string(kMaxCameras) +
                                                  " cameras, got " +
                                                  std::to_string(settings.rig.size()));
  for (const render::CameraSpec& c : settings.rig) render::check_camera(c);
  require(settings.egl_device >= -1,
          "the EGL device must be -1 (automatic) or a device index, got " +
              std::to_string(settings.egl_device));
  require(settings.shadow_map_size >= -1,
          "the shadow map size must be -1 (the renderer's default), 0 (no shadows) or more, got " +
              std::to_string(settings.shadow_map_size));
  if (settings.rig.empty()) {
    clear();
    return;
  }
  if (!renderer_ || town_ != &world.network() || town_name_ != world.config().town ||
      !(settings == settings_)) {
    clear();
    render::RendererOptions options;
    options.cameras = settings.rig;
    options.egl.device = settings.egl_device;
    if (settings.shadow_map_size >= 0) options.shadow_map_size = settings.shadow_map_size;
    renderer_ = std::make_unique<render::Renderer>(world.network(), world.scene(), options);
    town_ = &world.network();
    town_name_ = world.config().town;
    settings_ = settings;
    drain_.assign(frame_bytes(), 0);
  }
  while (renderer_->frames_in_flight() > 0) finish(drain_);
  renderer_->set_weather(world.weather());
  pose_.reset();
}

void Cameras::clear() {
  renderer_.reset();
  town_ = nullptr;
  town_name_.clear();
  settings_ = {};
  drain_.clear();
  pose_.reset();
}

int Cameras::width() const {
  return settings_.rig.empty() ? 0 : settings_.rig.front().width;
}

int Cameras::height() const {
  return settings_.rig.empty() ? 0 : settings_.rig.front().height;
}

std::size_t Cameras::image_bytes(std::size_t camera) const {
  // Runs for every camera of every frame: the message is built only on failure.
  if (camera >= settings_.rig.size())
    fail(ErrorCode::kInvalidArg,
         "camera " + std::to_string(camera) + " of " + std::to_string(settings_.rig.size()));
  const render::CameraSpec& c = settings_.rig[camera];
  return static_cast<std::size_t>(c.width) * static_cast<std::size_t>(c.height) * 3;
}

std::size_t Cameras::frame_bytes() const {
  std::size_t bytes = 0;
  for (std::size_t i = 0; i < settings_.rig.size(); ++i) bytes += image_bytes(i);
  return bytes;
}

int Cameras::frames_in_flight() const {
  return renderer_ ? renderer_->frames_in_flight() : 0;
}

const std::string& Cameras::device() const {
  require_enabled();
  return renderer_->device();
}

void Cameras::require_enabled() const {
  if (!renderer_) {
    fail(ErrorCode::kBadState,
         "the world renders no cameras: reset it with params.cameras 1 or 3 (it is 0)");
  }
}

void Cameras::take_snapshot(const world::World& world) {
  world.snapshot(snapshot_);
  if (!pose_) return;
  for (world::VehicleSnapshot& v : snapshot_.vehicles) {
    if (!v.ego) continue;
    v.pose.position.x = pose_->x;
    v.pose.position.y = pose_->y;
    v.pose.yaw = pose_->yaw;
    v.pose.rotation = {std::cos(pose_->yaw / 2), 0, 0, std::sin(pose_->yaw / 2)};
    // With relief the pose stands on the lane its heading picks (the deck, or the road below).
    if (world.network().has_relief()) {
      const map::Location loc = world.network().locate(pose_->x, pose_->y, pose_->yaw);
      v.pose.position.z = loc.lane != map::kNoLane ? loc.z : 0.0;
    }
  }
}

void Cameras::begin(const world::World& world) {
  require_enabled();
  if (renderer_->frames_in_flight() >= render::Renderer::kMaxFramesInFlight) {
    fail(ErrorCode::kBadState, std::to_string(render::Renderer::kMaxFramesInFlight) +
                                   " frames are in flight already: finish one first");
  }
  take_snapshot(world);
  renderer_->begin_frame(snapshot_);
}

void Cameras::finish(std::span<std::uint8_t> frame) {
  require_enabled();
  if (renderer_->frames_in_flight() == 0) {
    fail(ErrorCode::kBadState, "no frame in flight: begin one first");
  }
  if (frame.size() < frame_bytes())  // per frame: no message unless it fails
    fail(ErrorCode::kInvalidArg, "a frame of the cameras needs " + std::to_string(frame_bytes()) +
                                     " bytes, got " + std::to_string(frame.size()));
  std::array<std::span<std::uint8_t>, kMaxCameras> images;
  std::size_t at = 0;
  for (std::size_t i = 0; i < settings_.rig.size(); ++i) {
    images[i] = frame.subspan(at, image_bytes(i));
    at += image_bytes(i);
  }
  renderer_->finish_frame(std::span(images.data(), settings_.rig.size()));
}

void Cameras::render(const world::World& world, std::span<std::uint8_t> frame) {
  begin(world);
  finish(frame);
}

void Cameras::chase(const world::World& world, int width, int height,
                    std::span<std::uint8_t> image) {
  require_enabled();
  take_snapshot(world);
  renderer_->render_view(render::chase_camera(width, height), snapshot_, image);
}

void Cameras::set_pose(double x, double y, double yaw) {
  require(std::isfinite(x) && std::isfinite(y) && std::isfinite(yaw),
          "the render pose must be finite, got x " + std::to_string(x) + ", y " +
              std::to_string(y) + ", yaw " + std::to_string(yaw));
  pose_ = Pose2{x, y, yaw};
}

}  // namespace e2e::env
