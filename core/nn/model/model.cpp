#include "core/nn/model/model.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <sstream>

#include "core/base/error.hpp"
#include "core/nn/kernels/gemm.hpp"
#include "core/nn/layers/row_layer.hpp"
#include "core/nn/optim/gradient_clip.hpp"
#include "core/nn/optim/mse_loss.hpp"

namespace e2e::nn {
namespace {

constexpr int kMaxThreads = 256;

int resolve_threads(int threads) {
  if (threads < 0) fail(ErrorCode::kInvalidArg, "threads must be 0 (all cores) or positive");
  return std::min(kMaxThreads, threads == 0 ? std::max(1, omp_get_num_procs()) : threads);
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

const char* non_finite_name(float v) {
  return std::isnan(v) ? "NaN" : "infinite";
}

}  // namespace

Model::Model(ModelSpec spec, const ModelOptions& options)
    : spec_(std::move(spec)), options_(options), threads_(resolve_threads(options.threads)) {
  build_layers();
  std::size_t weights = 0;
  for (const ParameterInfo& p : params_.infos()) weights += p.size;
  if (weights > options_.max_parameters)
    fail(ErrorCode::kOutOfMemory, "the model spec's layers need " + std::to_string(weights) +
                                      " weights, more than the " +
                                      std::to_string(options_.max_parameters) + " allowed");
  params_.allocate();
  initialize_parameters(params_, options_.seed);
  adam_.reset(params_.count());
  loss_weights_.assign(static_cast<std::size_t>(outputs()), 1.0f);
  layer_data_.assign(layers_.size(), LayerData{});
  runs_.reserve(layers_.size());
}

Model::~Model() = default;

std::size_t Model::image_bytes_per_sample() const {
  return static_cast<std::size_t>(spec_.sequence) * spec_.image_h * spec_.image_w * spec_.image_c;
}

std::size_t Model::features_per_sample() const {
  return static_cast<std::size_t>(spec_.sequence) * spec_.features_per_step();
}

int Model::outputs() const {
  return layers_.back()->out_dims().c;
}

void Model::set_threads(int threads) {
  threads_ = resolve_threads(threads);
  if (profiling_) chain_seconds_.assign(static_cast<std::size_t>(threads_) * layers_.size(), 0.0);
}

void Model::set_loss_weights(const float* weights, std::size_t count) {
  if (count != static_cast<std::size_t>(outputs()))
    fail(ErrorCode::kInvalidArg, "loss weights: " + std::to_string(count) +
                                     " given, the model has " + std::to_string(outputs()) +
                                     " outputs");
  for (std::size_t i = 0; i < count; ++i)
    if (!std::isfinite(weights[i]) || weights[i] < 0)
      fail(ErrorCode::kInvalidArg,
           "loss weights[" + std::to_string(i) + "] must be finite and not negative");
  loss_weights_.assign(weights, weights + count);
}

void Model::check_batch(const BatchView& in) const {
  if (in.samples < 1) fail(ErrorCode::kInvalidArg, "samples must be at least 1");
  const std::size_t n = static_cast<std::size_t>(in.samples);
  if (in.images == nullptr) fail(ErrorCode::kInvalidArg, "images is NULL");
  if (in.image_bytes != n * image_bytes_per_sample()) {
    std::ostringstream o;
    o << "images has " << in.image_bytes << " bytes; " << n << " samples of this model need " << n
      << " x " << spec_.sequence << " x " << spec_.image_h << " x " << spec_.image_w << " x "
      << spec_.image_c << " = " << n * image_bytes_per_sample()
      << " (samples x steps x height x width x channels, uint8)";
    fail(ErrorCode::kInvalidArg, o.str());
  }
  const std::size_t per_step = static_cast<std::size_t>(spec_.features_per_step());
  if (in.feature_count != n * features_per_sample()) {
    std::ostringstream o;
    o << "features has " << in.feature_count << " floats; " << n << " samples need " << n << " x "
      << spec_.sequence << " x " << per_step << " = " << n * features_per_sample() << " (";
    for (std::size_t i = 0; i < spec_.vectors.size(); ++i)
      o << (i ? " + " : "") << spec_.vectors[i].name << " " << spec_.vectors[i].size;
    o << " per step)";
    fail(ErrorCode::kInvalidArg, o.str());
  }
  if (per_step > 0 && in.features == nullptr) fail(ErrorCode::kInvalidArg, "features is NULL");
  for (std::size_t i = 0; i < in.feature_count; ++i) {
    if (std::isfinite(in.features[i])) continue;
    const std::size_t sample = i / features_per_sample();
    const std::size_t step = i / per_step % spec_.sequence;
    std::size_t element = i % per_step;
    std::string input;
    for (const VectorInput& v : spec_.vectors) {
      if (element < static_cast<std::size_t>(v.size)) {
        input = v.name;
        break;
      }
      element -= static_cast<std::size_t>(v.size);
    }
    fail(ErrorCode::kInvalidArg, "features[" + std::to_string(i) + "] is " +
                                     non_finite_name(in.features[i]) + " (sample " +
                                     std::to_string(sample) + ", step " + std::to_string(step) +
                                     ", " + input + "[" + std::to_string(element) + "])");
  }
}

void Model::check_targets(int samples, const float* targets, std::size_t count) const {
  const std::size_t want = static_cast<std::size_t>(samples) * outputs();
  if (targets == nullptr) fail(ErrorCode::kInvalidArg, "targets is NULL");
  if (count != want)
    fail(ErrorCode::kInvalidArg,
         "targets has " + std::to_string(count) + " floats; " + std::to_string(samples) +
             " samples x " + std::to_string(outputs()) + " outputs = " + std::to_string(want));
  for (std::size_t i = 0; i < count; ++i)
    if (!std::isfinite(targets[i]))
      fail(ErrorCode::kInvalidArg,
           "targets[" + std::to_string(i) + "] is " + non_finite_name(targets[i]) + " (sample " +
               std::to_string(i / outputs()) + ", output " + std::to_string(i % outputs()) + ")");
}

// Lays out every buffer for `samples`, measuring first; only a larger batch or another thread
// count than before allocates.
void Model::ensure_capacity(int samples) {
  if (samples <= capacity_samples_ && threads_ == capacity_threads_) return;
  const int cap = std::max(samples, capacity_threads_ == threads_ ? capacity_samples_ : 0);
  std::vector<float*> scratch(layers_.size());
  std::vector<int> rows_in(layers_.size());
  outputs_.assign(layers_.size(), nullptr);
  grads_.assign(layers_.size(), nullptr);
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 0)
      arena_.begin_measure();
    else
      arena_.begin_allocate(arena_.used());
    int rows = cap * spec_.sequence;
    for (std::size_t i = 0; i < layers_.size(); ++i) {
      const Layer& l = *layers_[i];
      rows_in[i] = rows;
      rows = l.output_rows(rows);
      // Activations get kGemmPad floats of slack: the GEMM reads whole vectors past an image.
      const std::size_t out = static_cast<std::size_t>(rows) * l.out_dims().size() + kGemmPad;
      outputs_[i] = arena_.take_floats(out);
      grads_[i] = arena_.take_floats(out);
      scratch[i] = arena_.take_floats(l.scratch_floats(rows_in[i], threads_));
    }
  }
  for (std::size_t i = 0; i < layers_.size(); ++i) layers_[i]->set_scratch(scratch[i], rows_in[i]);
  capacity_samples_ = cap;
  capacity_threads_ = threads_;
}

RunContext Model::context(const BatchView& in, bool training) const {
  RunContext ctx;
  ctx.threads = threads_;
  ctx.training = training;
  ctx.seed = options_.seed;
  ctx.step = adam_.steps();
  ctx.features = in.features;
  ctx.feature_stride = spec_.features_per_step();
  return ctx;
}

// Fills layer_data_ for a batch: each layer's input (the camera bytes for the first), output and
// gradients, and its input row count.
void Model::describe_batch(const BatchView& in) {
  describe_layers(0, layers_.size(), in.samples * spec_.sequence, in.images, nullptr);
}

// The same for layers [first, last) alone, the first reading x_bytes (camera bytes) or x.
void Model::describe_layers(std::size_t first, std::size_t last, int rows,
                            const std::uint8_t* x_bytes, const float* x) {
  for (std::size_t i = first; i < last; ++i) {
    LayerData& d = layer_data_[i];
    d = LayerData{};
    if (i == first) {
      d.x_bytes = x_bytes;
      d.x = x;
    } else {
      d.x = outputs_[i - 1];
    }
    d.y = outputs_[i];
    d.dy = grads_[i];
    d.dx = needs_input_grad_[i] ? grads_[i - 1] : nullptr;
    d.rows = rows;
    rows = layers_[i]->output_rows(rows);
  }
}

// Splits layers [first, last) into runs: a chain of row layers executed image by image on each
// thread, or a single layer (a batch layer; or any layer when the images do not share out evenly
// between the threads, since a layer can then split single images).
void Model::plan_runs(std::size_t first, std::size_t last) {
  runs_.clear();  // capacity for every layer was reserved when the model was built
  for (std::size_t i = first; i < last;) {
    std::size_t j = i + 1;
    const int rows = layer_data_[i].rows;
    const bool even = rows % threads_ == 0 || rows >= 8 * threads_;
    if (layers_[i]->row_layer() != nullptr && even)
      while (j < last && layers_[j]->row_layer() != nullptr) ++j;
    runs_.push_back({i, j});
    i = j;
  }
}

void Model::forward(const BatchView& in, bool training) {
  describe_batch(in);
  plan_runs(0, layers_.size());
  run_forward(context(in, training));
}

void Model::set_profiling(bool on) {
  if (on) {
    profile_.assign(layers_.size(), LayerProfile{});
    chain_seconds_.assign(static_cast<std::size_t>(threads_) * layers_.size(), 0.0);
  }
  profiling_ = on;
}

// Adds the threads' time in each layer of the chain [i, j) over the threads that ran, and clears
// it for the next chain.
void Model::add_chain_profile(std::size_t i, std::size_t j, bool backward) {
  const int ran = std::max(1, std::min(threads_, layer_data_[i].rows));
  for (std::size_t k = i; k < j; ++k) {
    double sum = 0;
    for (int t = 0; t < threads_; ++t) {
      double& s = chain_seconds_[static_cast<std::size_t>(t) * layers_.size() + k];
      sum += s;
      s = 0;
    }
    (backward ? profile_[k].backward_s : profile_[k].forward_s) += sum / ran;
  }
}

void Model::add_flops(std::size_t k, bool backward) {
  const double flops = 2.0 * layers_[k]->multiply_adds(layer_data_[k].rows);
  if (!backward)
    profile_[k].forward_flops += flops;
  else if (trains(k))
    profile_[k].backward_flops += flops * (needs_input_grad_[k] ? 2 : 1);
  else if (needs_input_grad_[k])
    profile_[k].backward_flops += flops;
}

// The runs planned last, front to back.
void Model::run_forward(const RunContext& ctx) {
  const std::size_t n = layers_.size();
  for (const auto& run : runs_) {
    // Not a structured binding: clang 14 cannot capture one in the lambda below.
    const std::size_t i = run.first, j = run.second;
    // The clock is read only while profiling: this runs on every step.
    const auto start =
        profiling_ ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};
    if (j == i + 1) {
      layers_[i]->forward(layer_data_[i], ctx);
      if (profiling_) {
        profile_[i].forward_s += seconds_since(start);
        add_flops(i, false);
      }
      continue;
    }
    for (std::size_t k = i; k < j; ++k) layers_[k]->row_layer()->begin_forward(ctx);
    parallel_ranges(threads_, layer_data_[i].rows, [&](int tid, int begin, int end) {
      double* seconds =
          profiling_ ? chain_seconds_.data() + static_cast<std::size_t>(tid) * n : nullptr;
      for (int r = begin; r < end; ++r)
        for (std::size_t k = i; k < j; ++k) {
          const auto t0 = profiling_ ? std::chrono::steady_clock::now()
                                     : std::chrono::steady_clock::time_point{};
          layers_[k]->row_layer()->forward_rows(layer_data_[k], r, r + 1, tid, ctx);
          if (profiling_) seconds[k] += seconds_since(t0);
        }
    });
    if (profiling_) {
      add_chain_profile(i, j, false);
      for (std::size_t k = i; k < j; ++k) add_flops(k, false);
    }
  }
}

bool Model::runs_backward(std::size_t i) const {
  return trains(i) || needs_input_grad_[i];
}

void Model::set_features_frozen(bool frozen) {
  features_frozen_ = frozen;
  plan_gradients();
  // Frozen weights get no gradient: clear what an earlier step left, so that clipping's norm and
  // Adam see zeros there.
  if (frozen) std::fill(params_.grads(), params_.grads() + first_trained_parameter(), 0.0f);
}

std::size_t Model::first_trained_parameter() const {
  if (!features_frozen_) return 0;
  return features_end_ < param_begin_.size() ? param_begin_[features_end_] : params_.count();
}

// The runs of the last forward(), back to front.
void Model::backward(const BatchView& in) {
  run_backward(context(in, true));
}

void Model::run_backward(const RunContext& ctx) {
  const std::size_t n = layers_.size();
  for (auto run = runs_.rbegin(); run != runs_.rend(); ++run) {
    const std::size_t i = run->first, j = run->second;  // captured below: see run_forward
    // The clock is read only while profiling: this runs on every step.
    const auto start =
        profiling_ ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};
    if (j == i + 1) {
      if (runs_backward(i)) layers_[i]->backward(layer_data_[i], ctx);
      if (profiling_ && runs_backward(i)) {
        profile_[i].backward_s += seconds_since(start);
        add_flops(i, true);
      }
      continue;
    }
    for (std::size_t k = i; k < j; ++k)
      if (runs_backward(k)) layers_[k]->row_layer()->begin_backward(ctx);
    parallel_ranges(threads_, layer_data_[i].rows, [&](int tid, int begin, int end) {
      double* seconds =
          profiling_ ? chain_seconds_.data() + static_cast<std::size_t>(tid) * n : nullptr;
      for (int r = begin; r < end; ++r)
        for (std::size_t k = j; k-- > i;)
          if (runs_backward(k)) {
            const auto t0 = profiling_ ? std::chrono::steady_clock::now()
                                       : std::chrono::steady_clock::time_point{};
            layers_[k]->row_layer()->backward_rows(layer_data_[k], r, r + 1, tid, ctx);
            if (profiling_) seconds[k] += seconds_since(t0);
          }
    });
    for (std::size_t k = i; k < j; ++k)
      if (runs_backward(k)) layers_[k]->row_layer()->end_backward(ctx);
    if (profiling_) {
      add_chain_profile(i, j, true);
      for (std::size_t k = i; k < j; ++k)
        if (runs_backward(k)) add_flops(k, true);
    }
  }
}

void Model::predict(const BatchView& in, float* out, std::size_t out_count) {
  check_batch(in);
  const std::size_t need = static_cast<std::size_t>(in.samples) * outputs();
  if (out == nullptr) fail(ErrorCode::kInvalidArg, "output buffer is NULL");
  if (out_count < need)
    fail(ErrorCode::kBufferTooSmall, "output buffer holds " + std::to_string(out_count) +
                                         " floats, " + std::to_string(in.samples) + " samples x " +
                                         std::to_string(outputs()) + " outputs need " +
                                         std::to_string(need));
  ensure_capacity(in.samples);
  forward(in, false);
  std::memcpy(out, output(), sizeof(float) * need);
}

std::size_t Model::step_feature_size() const {
  return layers_[head_ - 1]->out_dims().size();  // head_ >= 1: the first layer reads the camera
}

void Model::step_features(const std::uint8_t* image, std::size_t image_bytes, const float* features,
                          std::size_t feature_count, float* out, std::size_t out_count) {
  const std::size_t per_step = static_cast<std::size_t>(spec_.features_per_step());
  const std::size_t image_need = image_bytes_per_sample() / spec_.sequence;
  if (image == nullptr) fail(ErrorCode::kInvalidArg, "step image is NULL");
  if (image_bytes != image_need)
    fail(ErrorCode::kInvalidArg, "step image has " + std::to_string(image_bytes) +
                                     " bytes; one step of this model is " +
                                     std::to_string(image_need));
  if (feature_count != per_step || (per_step > 0 && features == nullptr))
    fail(ErrorCode::kInvalidArg, "step features: " + std::to_string(feature_count) +
                                     " floats given, one step of this model takes " +
                                     std::to_string(per_step));
  for (std::size_t i = 0; i < feature_count; ++i)
    if (!std::isfinite(features[i]))
      fail(ErrorCode::kInvalidArg,
           "step features[" + std::to_string(i) + "] is " + non_finite_name(features[i]));
  if (out == nullptr || out_count < step_feature_size())
    fail(ErrorCode::kBufferTooSmall, "step feature buffer holds " + std::to_string(out_count) +
                                         " floats, a step gives " +
                                         std::to_string(step_feature_size()));
  ensure_capacity(1);
  RunContext ctx = context(BatchView{}, false);
  ctx.features = features;
  describe_layers(0, head_, 1, image, nullptr);
  plan_runs(0, head_);
  run_forward(ctx);
  std::memcpy(out, outputs_[head_ - 1], sizeof(float) * step_feature_size());
}

void Model::predict_from_step_features(const float* steps, std::size_t step_count, float* out,
                                       std::size_t out_count) {
  const std::size_t need = static_cast<std::size_t>(spec_.sequence) * step_feature_size();
  if (steps == nullptr || step_count != need)
    fail(ErrorCode::kInvalidArg,
         "step features: " + std::to_string(step_count) + " floats given; this model takes " +
             std::to_string(spec_.sequence) + " steps x " + std::to_string(step_feature_size()) +
             " = " + std::to_string(need));
  const std::size_t outs = static_cast<std::size_t>(outputs());
  if (out == nullptr || out_count < outs)
    fail(ErrorCode::kBufferTooSmall, "output buffer holds " + std::to_string(out_count) +
                                         " floats, the model has " + std::to_string(outs) +
                                         " outputs");
  if (head_ == layers_.size()) {  // no sequence layer: a step's features are the prediction
    std::memcpy(out, steps, sizeof(float) * outs);
    return;
  }
  ensure_capacity(1);
  // Into the per-step layers' own output buffer, which has the GEMM's slack after it.
  float* x = outputs_[head_ - 1];
  std::memcpy(x, steps, sizeof(float) * need);
  describe_layers(head_, layers_.size(), spec_.sequence, nullptr, x);
  plan_runs(head_, layers_.size());
  run_forward(context(BatchView{}, false));
  std::memcpy(out, output(), sizeof(float) * outs);
}

double Model::compute_gradients(const BatchView& in, const float* targets,
                                std::size_t target_count) {
  check_batch(in);
  check_targets(in.samples, targets, target_count);
  return timed_gradients(
      in.samples, targets, [&] { forward(in, true); }, [&] { backward(in); });
}

// Forward, loss and backward with their times: the part both kinds of batch share.
template <typename Forward, typename Backward>
double Model::timed_gradients(int samples, const float* targets, Forward&& forward_pass,
                              Backward&& backward_pass) {
  ensure_capacity(samples);
  const auto t0 = std::chrono::steady_clock::now();
  forward_pass();
  const double loss =
      mse_loss<float>(samples, outputs(), output(), targets, loss_weights_.data(), grads_.back());
  const auto t1 = std::chrono::steady_clock::now();
  backward_pass();
  step_times_ = {std::chrono::duration<double>(t1 - t0).count(), seconds_since(t1), 0.0};
  return loss;
}

// Clipping and one Adam step on the gradients just computed.
void Model::apply_gradients() {
  const auto t = std::chrono::steady_clock::now();
  last_gradient_norm_ = clip_by_global_norm(params_.grads(), params_.count(), options_.clip_norm);
  adam_.step(options_.adam, params_.values(), params_.grads(), first_trained_parameter());
  params_.mark_changed();
  step_times_.optimizer_s = seconds_since(t);
}

double Model::train_step(const BatchView& in, const float* targets, std::size_t target_count) {
  const double loss = compute_gradients(in, targets, target_count);
  apply_gradients();
  return loss;
}

double Model::evaluate_loss(const BatchView& in, const float* targets, std::size_t target_count) {
  check_batch(in);
  check_targets(in.samples, targets, target_count);
  ensure_capacity(in.samples);
  forward(in, false);
  return mse_loss<float>(in.samples, outputs(), output(), targets, loss_weights_.data(), nullptr);
}

void Model::check_shared(const SharedBatchView& in) const {
  if (head_ == layers_.size())
    fail(ErrorCode::kInvalidArg, "shared frames: model '" + spec_.name + "' has no sequence layer");
  if (in.samples < 1 || in.frames < 1 || in.frames > in.samples * spec_.sequence)
    fail(ErrorCode::kInvalidArg,
         "shared frames: samples must be at least 1 and frames 1..samples x sequence");
  const std::size_t step_bytes = image_bytes_per_sample() / spec_.sequence;
  const std::size_t per_step = static_cast<std::size_t>(spec_.features_per_step());
  const std::size_t frames = static_cast<std::size_t>(in.frames);
  if (in.images == nullptr || in.image_bytes != frames * step_bytes)
    fail(ErrorCode::kInvalidArg, "shared frames: images has " + std::to_string(in.image_bytes) +
                                     " bytes; " + std::to_string(frames) + " frames need " +
                                     std::to_string(frames * step_bytes));
  if (in.feature_count != frames * per_step || (per_step > 0 && in.features == nullptr))
    fail(ErrorCode::kInvalidArg, "shared frames: features has " + std::to_string(in.feature_count) +
                                     " floats; " + std::to_string(frames) + " frames need " +
                                     std::to_string(frames * per_step));
  for (std::size_t i = 0; i < in.feature_count; ++i)
    if (!std::isfinite(in.features[i]))
      fail(ErrorCode::kInvalidArg, "shared frames: features[" + std::to_string(i) + "] is " +
                                       non_finite_name(in.features[i]));
  const std::size_t steps = static_cast<std::size_t>(in.samples) * spec_.sequence;
  if (in.frame_of == nullptr || in.frame_of_count != steps)
    fail(ErrorCode::kInvalidArg,
         "shared frames: frame_of has " + std::to_string(in.frame_of_count) + " indices; " +
             std::to_string(in.samples) + " samples x " + std::to_string(spec_.sequence) +
             " steps need " + std::to_string(steps));
  for (std::size_t k = 0; k < steps; ++k)
    if (in.frame_of[k] < 0 || in.frame_of[k] >= in.frames)
      fail(ErrorCode::kInvalidArg, "shared frames: frame_of[" + std::to_string(k) + "] = " +
                                       std::to_string(in.frame_of[k]) + " is not a frame (0.." +
                                       std::to_string(in.frames - 1) + ")");
}

// The per-step layers on the distinct frames, then the head on the gathered sequences.
void Model::forward_shared(const SharedBatchView& in, bool training) {
  RunContext ctx = context(BatchView{}, training);
  ctx.features = in.features;
  describe_layers(0, head_, in.frames, in.images, nullptr);
  plan_runs(0, head_);
  run_forward(ctx);
  const std::size_t f = step_feature_size();
  const std::size_t steps = static_cast<std::size_t>(in.samples) * spec_.sequence;
  if (gathered_.size() < steps * f + kGemmPad) {
    gathered_.reset(steps * f + kGemmPad);
    gathered_grad_.reset(steps * f + kGemmPad);
  }
  const float* frame_features = outputs_[head_ - 1];
  for (std::size_t k = 0; k < steps; ++k)
    std::memcpy(gathered_.data() + k * f,
                frame_features + static_cast<std::size_t>(in.frame_of[k]) * f, sizeof(float) * f);
  describe_layers(head_, layers_.size(), static_cast<int>(steps), nullptr, gathered_.data());
  layer_data_[head_].dx = gathered_grad_.data();
  plan_runs(head_, layers_.size());
  run_forward(ctx);
}

// The head back to its gathered input, the steps' gradients added onto their frames, then the
// per-step layers once per frame.
void Model::backward_shared(const SharedBatchView& in) {
  RunContext ctx = context(BatchView{}, true);
  ctx.features = in.features;
  run_backward(ctx);  // the head's runs, planned last
  const std::size_t f = step_feature_size();
  const std::size_t steps = static_cast<std::size_t>(in.samples) * spec_.sequence;
  float* frame_grads = grads_[head_ - 1];
  std::memset(frame_grads, 0, sizeof(float) * static_cast<std::size_t>(in.frames) * f);
  for (std::size_t k = 0; k < steps; ++k) {
    float* to = frame_grads + static_cast<std::size_t>(in.frame_of[k]) * f;
    const float* from = gathered_grad_.data() + k * f;
    for (std::size_t i = 0; i < f; ++i) to[i] += from[i];
  }
  plan_runs(0, head_);
  run_backward(ctx);
}

double Model::compute_gradients(const SharedBatchView& in, const float* targets,
                                std::size_t target_count) {
  check_shared(in);
  check_targets(in.samples, targets, target_count);
  return timed_gradients(
      in.samples, targets, [&] { forward_shared(in, true); }, [&] { backward_shared(in); });
}

double Model::train_step(const SharedBatchView& in, const float* targets,
                         std::size_t target_count) {
  const double loss = compute_gradients(in, targets, target_count);
  apply_gradients();
  return loss;
}

double Model::evaluate_loss(const SharedBatchView& in, const float* targets,
                            std::size_t target_count) {
  check_shared(in);
  check_targets(in.samples, targets, target_count);
  ensure_capacity(in.samples);
  forward_shared(in, false);
  return mse_loss<float>(in.samples, outputs(), output(), targets, loss_weights_.data(), nullptr);
}

}  // namespace e2e::nn
