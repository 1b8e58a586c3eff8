#pragma once
// A trained model driving: each control step it takes the centre camera frame and the
// measurements, and returns the command. For a sequence model (the CNN-LSTM) it keeps the
// per-step features of the last (sequence - 1) x interval + 1 frames in a ring buffer, so a step
// costs one pass of the convolutional layers however many sequences the frame takes part in.
//
// Inputs, as the trainer builds them (model_inputs.hpp): the frame (height x width x 3 RGB
// bytes, the model's image size), [speed / 100, speed limit / 100, red light] and the HLC one-hot;
// the red light counts within the spec's red_light_horizon only, as the model was trained.
// The sequence is the frames of steps t - (S-1) k, ..., t - k, t, oldest first (k: the sequence
// interval, 3 by default: the data are recorded at every 20 Hz step and the trainer takes every
// third frame). Until S-1 intervals have passed since reset(), missing older steps are the oldest
// frame seen so far, repeated (at the first step all S are that frame).
//
// Controls from the outputs (steer, throttle, brake), as in the paper's code:
//   steer    = the prediction clamped to [-1, 1];
//   brake    = the prediction clamped to [0, 1] when it exceeds the brake threshold (0.4), else 0;
//   throttle = 0 while braking, else the prediction clamped to [0, 1].
// A non-finite prediction is Error(kBadState) naming the output (the weights are broken).
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/nn/model/driving_inputs.hpp"
#include "core/nn/model/model.hpp"
#include "core/world/measurements.hpp"
#include "core/world/vehicle_control.hpp"

namespace e2e::agents {

struct ModelDriverOptions {
  double brake_threshold = nn::kPaperBrakeThreshold;  // brake only above this predicted brake
  int sequence_interval = 3;  // control steps between the frames of a sequence
  // The model's kernels. 0: one thread, measured fastest on the 2-core machine: one frame per
  // step is too little work to share, and the software rasteriser wants the other core (two
  // threads ran 2 to 5 times slower there). Give a count to use more.
  int threads = 0;
};

class ModelDriver {
 public:
  // Error(kInvalidArg) for a model whose outputs are not exactly steer, throttle, brake (3), whose
  // vector inputs are not the 7 of model_inputs.hpp, for a sequence interval below 1 or a
  // non-finite brake threshold.
  ModelDriver(std::unique_ptr<nn::Model> model, ModelDriverOptions options = {});
  // The checkpoint's model; its errors name the path (kIo missing, kFormat corrupt).
  static ModelDriver from_checkpoint(const std::string& path, ModelDriverOptions options = {});

  const nn::Model& model() const { return *model_; }
  const ModelDriverOptions& options() const { return options_; }
  int frame_height() const { return model_->spec().image_h; }
  int frame_width() const { return model_->spec().image_w; }
  int frame_channels() const { return model_->spec().image_c; }
  std::size_t frame_bytes() const;
  // Frames the ring buffer keeps: (sequence - 1) x interval + 1.
  int history_steps() const { return static_cast<int>(slots_); }

  // Forgets every frame: the next drive() starts a new sequence.
  void reset();
  // This step's command. Error(kInvalidArg) for a frame of another size.
  world::VehicleControl drive(std::span<const std::uint8_t> frame, const world::Measurements& m);

  // Of the last drive(): the raw outputs (steer, throttle, brake) and, oldest first, the index of
  // each frame fed to the model (0 is the first frame after reset()).
  const std::array<float, 3>& last_prediction() const { return prediction_; }
  const std::vector<std::int64_t>& last_sequence() const { return sequence_frames_; }

  // The mapping described above, exposed for tests and documentation.
  static world::VehicleControl controls_from(const std::array<float, 3>& prediction,
                                             double brake_threshold);

 private:
  std::unique_ptr<nn::Model> model_;
  ModelDriverOptions options_;
  std::size_t slots_ = 1;
  std::size_t feature_size_ = 0;
  std::vector<float> ring_;      // slots_ x feature_size_ per-step features
  std::vector<float> sequence_;  // sequence x feature_size_, what the head gets
  std::vector<std::int64_t> sequence_frames_;
  std::int64_t frames_ = 0;  // since reset()
  std::array<float, 3> prediction_{};
};

}  // namespace e2e::agents
