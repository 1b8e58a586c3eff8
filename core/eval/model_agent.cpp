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
  env::CameraSettings settings;
  settings.rig = {camera_};
  cameras_.sync(world, settings);
  driver_.reset();
  seen_ = false;
}

world::VehicleControl ModelAgent::act(const world::World& world) {
  if (!cameras_.enabled()) fail(ErrorCode::kBadState, "model agent: act() before reset()");
  cameras_.render(world, image_);
  seen_ = true;
  return driver_.drive(image_, world.measurements());
}

CameraFrame ModelAgent::camera() const {
  return CameraFrame{seen_ ? image_.data() : nullptr, camera_.width, camera_.height};
}

}  // namespace e2e::eval
