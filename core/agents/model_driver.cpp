#include "core/agents/model_driver.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

#include "core/base/error.hpp"
#include "core/nn/io/checkpoint.hpp"
#include "core/nn/model/driving_inputs.hpp"

namespace e2e::agents {
namespace {

constexpr const char* kOutputNames[3] = {"steer", "throttle", "brake"};

nn::ModelOptions model_options(const ModelDriverOptions& o) {
  nn::ModelOptions m;
  m.threads = o.threads == 0 ? 1 : std::max(1, o.threads);  // the constructor checks the value
  return m;
}

}  // namespace

ModelDriver::ModelDriver(std::unique_ptr<nn::Model> model, ModelDriverOptions options)
    : model_(std::move(model)), options_(options) {
  require(model_ != nullptr, "model driver: no model");
  const nn::ModelSpec& spec = model_->spec();
  require(model_->outputs() == 3, "model driver: model '" + spec.name + "' has " +
                                      std::to_string(model_->outputs()) +
                                      " outputs; driving needs 3 (steer, throttle, brake)");
  require(spec.features_per_step() == nn::kModelFeatures,
          "model driver: model '" + spec.name + "' takes " +
              std::to_string(spec.features_per_step()) + " vector inputs per step; driving gives " +
              std::to_string(nn::kModelFeatures) + " (measurements 3, hlc 4)");
  require(options_.sequence_interval >= 1,
          "model driver: sequence interval must be at least 1, got " +
              std::to_string(options_.sequence_interval));
  require(std::isfinite(options_.brake_threshold), "model driver: brake threshold must be finite");
  require(options_.threads >= 0, "model driver: threads must be 0 (automatic: 1) or more, got " +
                                     std::to_string(options_.threads));
  model_->set_threads(options_.threads == 0 ? 1 : options_.threads);
  slots_ = static_cast<std::size_t>(spec.sequence - 1) *
               static_cast<std::size_t>(options_.sequence_interval) +
           1;
  feature_size_ = model_->step_feature_size();
  ring_.assign(slots_ * feature_size_, 0.0f);
  sequence_.assign(static_cast<std::size_t>(spec.sequence) * feature_size_, 0.0f);
  sequence_frames_.assign(static_cast<std::size_t>(spec.sequence), 0);
}

ModelDriver ModelDriver::from_checkpoint(const std::string& path, ModelDriverOptions options) {
  return ModelDriver(nn::load_checkpoint(path, model_options(options)), options);
}

std::size_t ModelDriver::frame_bytes() const {
  const nn::ModelSpec& s = model_->spec();
  return static_cast<std::size_t>(s.image_h) * s.image_w * s.image_c;
}

void ModelDriver::reset() {
  frames_ = 0;
}

world::VehicleControl ModelDriver::controls_from(const std::array<float, 3>& p,
                                                 double brake_threshold) {
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(p[static_cast<std::size_t>(i)]))
      fail(ErrorCode::kBadState,
           std::string("model driver: the model predicted a non-finite ") + kOutputNames[i]);
  world::VehicleControl c;
  c.steer = std::clamp(static_cast<double>(p[0]), -1.0, 1.0);
  if (p[2] > static_cast<float>(brake_threshold)) {  // in float: 0.4f is not above 0.4
    c.brake = std::clamp(static_cast<double>(p[2]), 0.0, 1.0);
    c.throttle = 0;
  } else {
    c.brake = 0;
    c.throttle = std::clamp(static_cast<double>(p[1]), 0.0, 1.0);
  }
  return c;
}

world::VehicleControl ModelDriver::drive(std::span<const std::uint8_t> frame,
                                         const world::Measurements& m) {
  if (frame.size() != frame_bytes())
    fail(ErrorCode::kInvalidArg,
         "model driver: the frame has " + std::to_string(frame.size()) + " bytes; model '" +
             model_->spec().name + "' takes " + std::to_string(frame_height()) + " x " +
             std::to_string(frame_width()) + " x " + std::to_string(frame_channels()) + " = " +
             std::to_string(frame_bytes()));
  float measurements[nn::kModelMeasurements];
  const bool red =
      nn::red_light_input(nn::light_marked(static_cast<int>(m.light), model_->spec().light_input),
                          m.light_distance_m, model_->spec().red_light_horizon_m);
  nn::model_measurements(m.speed_kmh, m.speed_limit_kmh, red, measurements);
  float features[nn::kModelFeatures];
  nn::model_features(measurements, static_cast<std::int32_t>(m.command), features);

  // This frame's features, once, into its slot of the ring.
  const std::size_t slot = static_cast<std::size_t>(frames_) % slots_;
  model_->step_features(frame.data(), frame.size(), features, nn::kModelFeatures,
                        ring_.data() + slot * feature_size_, feature_size_);
  // Step j of the sequence (oldest first) is the frame (S-1-j) intervals back, or the oldest
  // frame kept when that one has not been seen yet.
  const std::int64_t steps = model_->spec().sequence;
  for (std::int64_t j = 0; j < steps; ++j) {
    const std::int64_t back =
        std::min<std::int64_t>((steps - 1 - j) * options_.sequence_interval, frames_);
    const std::int64_t index = frames_ - back;
    const std::size_t from = static_cast<std::size_t>(index) % slots_;
    std::memcpy(sequence_.data() + static_cast<std::size_t>(j) * feature_size_,
                ring_.data() + from * feature_size_, sizeof(float) * feature_size_);
    sequence_frames_[static_cast<std::size_t>(j)] = index;
  }
  ++frames_;
  model_->predict_from_step_features(sequence_.data(), sequence_.size(), prediction_.data(),
                                     prediction_.size());
  return controls_from(prediction_, options_.brake_threshold);
}

}  // namespace e2e::agents
