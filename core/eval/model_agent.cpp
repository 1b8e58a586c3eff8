#include "core/eval/model_agent.hpp"

#include <span>
#include <utility>

#include "core/base/error.hpp"

namespace e2e::eval {

render::CameraSpec centre_camera() {
  for (const render::CameraSpec& c : render::paper_camera_rig())
    if (c.name == "center") return c;
  fail(ErrorCode::kInternal, "the paper's camera rig has no centre camera");
}

ModelAgent::ModelAgent(agents::ModelDriver driver, render::CameraSpec camera)
    : driver_(std::move(driver)), camera_(std::move(camera)) {
  render::check_camera(camera_);
  if (driver_.frame_height() != camera_.height || driver_.frame_width() != camera_.width ||
      driver_.frame_channels() != 3)
    fail(ErrorCode::kInvalidArg,
         "model '" + driver_.model().spec().name + "' takes images of " +
             std::to_string(driver_.frame_height()) + "x" + std::to_string(driver_.frame_width()) +
             "x" + std::to_string(driver_.frame_channels()) + " (height x width x channels); the " +
             camera_.name + " camera gives " + std::to_string(camera_.height) + "x" +
             std::to_string(camera_.width) + "x3");
  image_.assign(driver_.frame_bytes(), 0);
}

ModelAgent::~ModelAgent() = default;

std::unique_ptr<ModelAgent> ModelAgent::from_checkpoint(const std::string& path,
                                                        const agents::ModelDriverOptions& options) {
  return std::make_unique<ModelAgent>(agents::ModelDriver::from_checkpoint(path, options));
}

void ModelAgent::reset(const world::World& world, std::uint64_t) {
  if (!renderer_ || town_ != &world.network() || town_name_ != world.config().town) {
    renderer_.reset();
    render::RendererOptions options;
    options.cameras = {camera_};
    renderer_ = std::make_unique<render::Renderer>(world.network(), world.scene(), options);
    town_ = &world.network();
    town_name_ = world.config().town;
  }
  renderer_->set_weather(world.weather());
  driver_.reset();
  seen_ = false;
}

world::VehicleControl ModelAgent::act(const world::World& world) {
  if (!renderer_) fail(ErrorCode::kBadState, "model agent: act() before reset()");
  world.snapshot(snapshot_);
  const std::span<std::uint8_t> image(image_);
  renderer_->render(snapshot_, std::span<const std::span<std::uint8_t>>(&image, 1));
  seen_ = true;
  return driver_.drive(image_, world.measurements());
}

CameraFrame ModelAgent::camera() const {
  return CameraFrame{seen_ ? image_.data() : nullptr, camera_.width, camera_.height};
}

}  // namespace e2e::eval
