#include <algorithm>
#include <cstring>
#include <numeric>

#include "core/base/error.hpp"
#include "core/nn/kernels/conv2d_kernels.hpp"
#include "core/nn/layers/layer_factory.hpp"
#include "core/nn/layers/row_layer.hpp"

namespace e2e::nn {
namespace {

// Convolution with an optional fused ReLU. Images are split between threads (in the forward pass
// by output rows too when they do not divide evenly). Each thread accumulates its own weight
// gradient, and the partial sums are added in thread order.
class ConvLayer final : public RowLayer {
 public:
  ConvLayer(std::string name, const Dims& in, const Dims& out, const ConvGeometry& g, bool relu,
            ParameterSet& params)
      : RowLayer(std::move(name), in, out), g_(g), relu_(relu), params_(params) {
    const double field = static_cast<double>(g.kernel_h) * g.kernel_w;
    ParameterInfo w;
    w.name = this->name() + ".weight";
    w.shape = {g.out_c, g.kernel_h, g.kernel_w, g.in_c};
    w.export_axes = {0, 3, 1, 2};  // PyTorch's [out, in, kh, kw]
    w.init = InitKind::kGlorotUniform;
    w.fan_in = field * g.in_c;
    w.fan_out = field * g.out_c;
    w_id_ = params.add(std::move(w));
    ParameterInfo b;
    b.name = this->name() + ".bias";
    b.shape = {g.out_c};
    b_id_ = params.add(std::move(b));
  }

  bool has_parameters() const override { return true; }
  double multiply_adds(int rows) const override {
    return static_cast<double>(rows) * g_.pixels() * g_.out_c * g_.patch();
  }

  std::size_t scratch_floats(int, int threads) const override {
    return packed_floats() + static_cast<std::size_t>(threads) * per_thread_floats();
  }

  void set_scratch(float* scratch, int) override {
    w_kc_ = scratch;
    w_ck_ = w_kc_ + static_cast<std::size_t>(g_.patch()) * g_.out_c_stride();
    per_thread_ = w_kc_ + packed_floats();
    packed_version_ = 0;
  }

  // Images that do not divide evenly between the threads (batch-1 inference, 5 frames of one
  // sequence) are cut into parts of output rows so that every thread gets the same share.
  void forward(const LayerData& d, const RunContext& ctx) override {
    const int oh = g_.out_h();
    const int parts = std::min(oh, ctx.threads / std::gcd(d.rows, ctx.threads));
    if (parts <= 1) {
      RowLayer::forward(d, ctx);
      return;
    }
    begin_forward(ctx);
    const float* bias = params_.value(b_id_);
    parallel_ranges(ctx.threads, d.rows * parts, [&](int, int begin, int end) {
      for (int item = begin; item < end; ++item) {
        const int r = item / parts, q = item % parts;
        conv2d_forward(g_, d.x + r * g_.in_size(), w_kc_, bias, relu_, d.y + r * g_.out_size(),
                       oh * q / parts, oh * (q + 1) / parts);
      }
    });
  }

  void begin_forward(const RunContext&) override { refresh_packed_weights(); }

  void forward_rows(const LayerData& d, int begin, int end, int, const RunContext&) override {
    const float* bias = params_.value(b_id_);
    for (int r = begin; r < end; ++r)
      conv2d_forward(g_, d.x + r * g_.in_size(), w_kc_, bias, relu_, d.y + r * g_.out_size(), 0,
                     g_.out_h());
  }

  void begin_backward(const RunContext& ctx) override {
    refresh_packed_weights();
    for (int t = 0; t < ctx.threads; ++t)
      std::fill(thread_partial(t), thread_partial(t) + partial_floats(), 0.0f);
  }

  void backward_rows(const LayerData& d, int begin, int end, int tid, const RunContext&) override {
    float* dw = thread_partial(tid);
    float* db = dw + static_cast<std::size_t>(g_.out_c) * g_.patch_stride();
    for (int r = begin; r < end; ++r)
      conv2d_backward(g_, d.x + r * g_.in_size(), relu_ ? d.y + r * g_.out_size() : nullptr,
                      d.dy + r * g_.out_size(), dw, db,
                      d.dx != nullptr ? d.dx + r * g_.in_size() : nullptr, w_ck_,
                      thread_block(tid));
  }

  void end_backward(const RunContext& ctx) override {
    float* gw = params_.grad(w_id_);
    float* gb = params_.grad(b_id_);
    const int k = g_.patch(), ks = g_.patch_stride();
    std::fill(gw, gw + static_cast<std::size_t>(g_.out_c) * k, 0.0f);
    std::fill(gb, gb + g_.out_c, 0.0f);
    for (int t = 0; t < ctx.threads; ++t) {
      const float* dw = thread_partial(t);
      const float* db = dw + static_cast<std::size_t>(g_.out_c) * ks;
      for (int o = 0; o < g_.out_c; ++o) {
        for (int e = 0; e < k; ++e) gw[o * k + e] += dw[o * ks + e];
        gb[o] += db[o];
      }
    }
  }

 private:
  std::size_t packed_floats() const {
    return static_cast<std::size_t>(g_.patch()) * g_.out_c_stride() +
           (conv_backward_weights_floats(g_) + 15) / 16 * 16;
  }
  std::size_t partial_floats() const {
    return static_cast<std::size_t>(g_.out_c) * g_.patch_stride() + g_.out_c;
  }
  // Kept a multiple of 16 floats so every thread's block starts on a cache line.
  std::size_t per_thread_floats() const {
    return (conv_scratch_floats(g_) + partial_floats() + 15) / 16 * 16;
  }
  float* thread_block(int tid) const { return per_thread_ + tid * per_thread_floats(); }
  float* thread_partial(int tid) const { return thread_block(tid) + conv_scratch_floats(g_); }

  void refresh_packed_weights() {
    if (packed_version_ == params_.version()) return;
    conv_pack_forward_weights(g_, params_.value(w_id_), w_kc_);
    conv_pack_backward_weights(g_, params_.value(w_id_), w_ck_);
    packed_version_ = params_.version();
  }

  ConvGeometry g_;
  bool relu_;
  ParameterSet& params_;
  int w_id_ = -1, b_id_ = -1;
  float* w_kc_ = nullptr;
  float* w_ck_ = nullptr;
  float* per_thread_ = nullptr;
  std::uint64_t packed_version_ = 0;
};

}  // namespace

std::unique_ptr<Layer> make_conv_layer(std::string name, const Dims& in, const ConvSettings& s,
                                       ParameterSet& params) {
  if (!in.image) fail(ErrorCode::kFormat, "conv needs an image input, got " + in.str());
  if (s.filters <= 0 || s.kernel_h <= 0 || s.kernel_w <= 0 || s.stride_h <= 0 || s.stride_w <= 0)
    fail(ErrorCode::kFormat, "conv filters, kernel and stride must be positive");
  if (s.kernel_h > in.h || s.kernel_w > in.w)
    fail(ErrorCode::kFormat, "conv kernel " + std::to_string(s.kernel_h) + "x" +
                                 std::to_string(s.kernel_w) + " is larger than its input " +
                                 in.str());
  const ConvGeometry g{in.h, in.w, in.c, s.filters, s.kernel_h, s.kernel_w, s.stride_h, s.stride_w};
  return std::make_unique<ConvLayer>(
      std::move(name), in, Dims{g.out_h(), g.out_w(), s.filters, true}, g, s.relu, params);
}

}  // namespace e2e::nn
