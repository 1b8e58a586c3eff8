#pragma once
// A trainable model built from a ModelSpec: layers, parameters, Adam state and one arena for
// activations, gradients and kernel scratch. Inputs are caller buffers used in place: images as
// samples x steps x H x W x C bytes, vector inputs as samples x steps x features floats (the
// spec's inputs concatenated in order), targets and outputs as samples x outputs floats.
// Not thread-safe: one model is used by one thread at a time; its kernels use `threads` threads.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/nn/layers/layer.hpp"
#include "core/nn/model/model_spec.hpp"
#include "core/nn/model/parameter_set.hpp"
#include "core/nn/optim/adam.hpp"
#include "core/nn/tensor/arena.hpp"

namespace e2e::nn {

struct ModelOptions {
  std::uint64_t seed = 1;  // weight initialisation and dropout masks
  int threads = 0;         // 0: every core
  AdamConfig adam;
  double clip_norm = 0;  // clip gradients to this global L2 norm; 0: no clipping
  // A spec whose weights outnumber this is refused (Error kOutOfMemory) before they are
  // allocated: the checkpoint reader allows the weights its file holds, so that a small file
  // cannot ask for gigabytes.
  std::size_t max_parameters = SIZE_MAX;
};

struct BatchView {
  int samples = 0;
  const std::uint8_t* images = nullptr;
  std::size_t image_bytes = 0;
  const float* features = nullptr;
  std::size_t feature_count = 0;
};

// Sequences whose steps share frames (the CNN-LSTM's overlapping windows of one episode): the
// distinct frames (frames x H x W x C bytes, frames x features-per-step floats) and, per sample
// and step, the frame it takes (frame_of: samples x sequence indices < frames). Each frame runs
// through the per-step layers once; the gradients of every step that shares it add up there.
struct SharedBatchView {
  int samples = 0, frames = 0;
  const std::uint8_t* images = nullptr;
  std::size_t image_bytes = 0;
  const float* features = nullptr;
  std::size_t feature_count = 0;
  const std::int32_t* frame_of = nullptr;
  std::size_t frame_of_count = 0;
};

// Wall time of the last train_step / compute_gradients, in seconds: the forward pass (with the
// loss), the backward pass and the optimiser (clipping and Adam; 0 for compute_gradients).
struct StepTimes {
  double forward_s = 0, backward_s = 0, optimizer_s = 0;
};

// One layer's share of the passes run while profiling (Model::set_profiling): wall time (in a
// chain of row layers run image by image, the threads' time in this layer over the threads) and
// floating-point operations of its GEMMs (2 per multiply-add, Layer::multiply_adds).
struct LayerProfile {
  double forward_s = 0, backward_s = 0;
  double forward_flops = 0, backward_flops = 0;
};

class Model {
 public:
  // Builds the layers (Error(kFormat) naming the spec line if they do not fit together) and
  // initialises the weights from options.seed.
  Model(ModelSpec spec, const ModelOptions& options);
  ~Model();
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;

  const ModelSpec& spec() const noexcept { return spec_; }
  const ModelOptions& options() const noexcept { return options_; }
  std::size_t image_bytes_per_sample() const;
  std::size_t features_per_sample() const;
  int outputs() const;
  int threads() const noexcept { return threads_; }

  void set_threads(int threads);
  void set_adam(const AdamConfig& adam) { options_.adam = adam; }
  void set_clip_norm(double clip_norm) { options_.clip_norm = clip_norm; }
  // One weight per output (all 1 by default); Error(kInvalidArg) for a wrong count or a
  // negative or non-finite weight.
  void set_loss_weights(const float* weights, std::size_t count);
  const std::vector<float>& loss_weights() const noexcept { return loss_weights_; }

  // out gets samples x outputs floats; out_count is its capacity.
  void predict(const BatchView& in, float* out, std::size_t out_count);

  // A driver's split of predict() for one sample, so that each camera frame costs one pass of the
  // per-step layers however many sequences it appears in. The per-step layers are those before
  // the lstm (all of them without one); the head is the lstm and what follows (nothing without
  // one). step_features() runs the per-step layers on one step (image_h x image_w x image_c
  // bytes and features_per_step() floats) into step_feature_size() floats;
  // predict_from_step_features() runs the head on `sequence` such vectors, oldest first, into
  // outputs() floats. Together they give what predict() gives for that sample; once warm neither
  // allocates. Error(kInvalidArg) for wrong sizes or null buffers.
  std::size_t step_feature_size() const;
  void step_features(const std::uint8_t* image, std::size_t image_bytes, const float* features,
                     std::size_t feature_count, float* out, std::size_t out_count);
  void predict_from_step_features(const float* steps, std::size_t step_count, float* out,
                                  std::size_t out_count);
  // Forward, MSE, backward, clipping and one Adam step; returns the loss before the step.
  double train_step(const BatchView& in, const float* targets, std::size_t target_count);
  // Forward, MSE and backward only: parameters().grads() then hold d loss / d weights.
  double compute_gradients(const BatchView& in, const float* targets, std::size_t target_count);
  double evaluate_loss(const BatchView& in, const float* targets, std::size_t target_count);
  // The same on shared frames: equal (to rounding) to the calls on the batch with every step's
  // frame copied out. Error(kInvalidArg) for a model without a sequence layer, wrong sizes or a
  // frame index out of range.
  double train_step(const SharedBatchView& in, const float* targets, std::size_t target_count);
  double compute_gradients(const SharedBatchView& in, const float* targets,
                           std::size_t target_count);
  double evaluate_loss(const SharedBatchView& in, const float* targets, std::size_t target_count);

  // Freezing the feature extractor (the layers before the first concat, dense or lstm: the
  // convolutional part of the paper's models) keeps its weights as they are in training steps:
  // their backward pass is not run and Adam leaves them (and their moments) alone, so a step
  // costs the head's backward only. Off by default; not saved in checkpoints.
  void set_features_frozen(bool frozen);
  bool features_frozen() const noexcept { return features_frozen_; }
  // Layers [0, feature_layers()) are the feature extractor.
  std::size_t feature_layers() const noexcept { return features_end_; }

  ParameterSet& parameters() noexcept { return params_; }
  const ParameterSet& parameters() const noexcept { return params_; }
  Adam& optimizer() noexcept { return adam_; }
  const Adam& optimizer() const noexcept { return adam_; }
  double last_gradient_norm() const noexcept { return last_gradient_norm_; }
  const StepTimes& last_step_times() const noexcept { return step_times_; }
  // Per-layer time and FLOPs of every pass from now on (on: clears what was gathered; off:
  // stops, keeping it). Costs two clock reads per layer and image.
  void set_profiling(bool on);
  bool profiling() const noexcept { return profiling_; }
  // One entry per layer (layers()), summed over the passes profiled.
  const std::vector<LayerProfile>& layer_profile() const noexcept { return profile_; }
  // The predictions of the last predict/train_step/evaluate_loss: samples x outputs floats, valid
  // until the next call (a trainer reads per-output losses from them without a second pass).
  const float* last_outputs() const noexcept { return outputs_.empty() ? nullptr : output(); }
  const std::vector<std::unique_ptr<Layer>>& layers() const noexcept { return layers_; }
  // Bytes held for activations, gradients and scratch (grows with the largest batch seen).
  std::size_t arena_bytes() const noexcept { return arena_.capacity(); }

 private:
  void build_layers();
  void plan_gradients();
  // The flat index of the first parameter training changes (0 unless the features are frozen).
  std::size_t first_trained_parameter() const;
  bool trains(std::size_t layer) const {
    return layers_[layer]->has_parameters() && !(features_frozen_ && layer < features_end_);
  }
  void check_batch(const BatchView& in) const;
  void check_targets(int samples, const float* targets, std::size_t count) const;
  void ensure_capacity(int samples);
  RunContext context(const BatchView& in, bool training) const;
  void describe_batch(const BatchView& in);
  void describe_layers(std::size_t first, std::size_t last, int rows, const std::uint8_t* x_bytes,
                       const float* x);
  void plan_runs(std::size_t first, std::size_t last);
  bool runs_backward(std::size_t i) const;
  void forward(const BatchView& in, bool training);
  void run_forward(const RunContext& ctx);
  void backward(const BatchView& in);
  void check_shared(const SharedBatchView& in) const;
  void forward_shared(const SharedBatchView& in, bool training);
  void backward_shared(const SharedBatchView& in);
  void run_backward(const RunContext& ctx);
  void add_chain_profile(std::size_t i, std::size_t j, bool backward);
  void add_flops(std::size_t k, bool backward);
  template <typename Forward, typename Backward>
  double timed_gradients(int samples, const float* targets, Forward&& forward_pass,
                         Backward&& backward_pass);
  void apply_gradients();
  const float* output() const { return outputs_.back(); }

  ModelSpec spec_;
  ModelOptions options_;
  int threads_ = 1;
  std::vector<std::unique_ptr<Layer>> layers_;
  std::vector<bool> needs_input_grad_;
  std::size_t head_ = 0;  // the first layer that consumes a sequence (the lstm), or layers_.size()
  std::size_t features_end_ = 0;          // the first layer after the feature extractor
  std::vector<std::size_t> param_begin_;  // each layer's first parameter in the flat block
  bool features_frozen_ = false;
  ParameterSet params_;
  Adam adam_;
  std::vector<float> loss_weights_;
  double last_gradient_norm_ = 0;
  StepTimes step_times_;
  bool profiling_ = false;
  std::vector<LayerProfile> profile_;
  std::vector<double> chain_seconds_;  // profiling a chain: threads x layers seconds

  Arena arena_;
  int capacity_samples_ = 0;
  int capacity_threads_ = 0;
  std::vector<float*> outputs_, grads_;
  std::vector<LayerData> layer_data_;  // each layer's buffers for the current batch
  std::vector<std::pair<std::size_t, std::size_t>> runs_;  // [first, last) layers run together
  // Shared frames: the head's input gathered from the frames' step features, and its gradient
  // (samples x sequence x step features, with the GEMM's slack).
  AlignedBuffer<float> gathered_, gathered_grad_;
};

}  // namespace e2e::nn
