#include "core/base/error.hpp"
#include "core/nn/kernels/dense_kernels.hpp"
#include "core/nn/kernels/elementwise_kernels.hpp"
#include "core/nn/layers/layer_factory.hpp"

namespace e2e::nn {
namespace {

// Fully connected with an optional fused ReLU. Its GEMMs are small (a few million
// multiply-adds per batch), so it runs on the calling thread.
class DenseLayer final : public Layer {
 public:
  DenseLayer(std::string name, const Dims& in, int units, bool relu, ParameterSet& params)
      : Layer(std::move(name), in, Dims{1, 1, units, false}),
        g_{in.c, units},
        relu_(relu),
        params_(params) {
    ParameterInfo w;
    w.name = this->name() + ".weight";
    w.shape = {g_.in, g_.out};
    w.export_axes = {1, 0};  // PyTorch's [out, in]
    w.init = InitKind::kGlorotUniform;
    w.fan_in = g_.in;
    w.fan_out = g_.out;
    w_id_ = params.add(std::move(w));
    ParameterInfo b;
    b.name = this->name() + ".bias";
    b.shape = {g_.out};
    b_id_ = params.add(std::move(b));
  }

  bool has_parameters() const override { return true; }
  double multiply_adds(int rows) const override {
    return static_cast<double>(rows) * g_.in * g_.out;
  }

  std::size_t scratch_floats(int max_rows, int) const override {
    return packed_floats() + static_cast<std::size_t>(max_rows) * g_.out_stride();
  }

  void set_scratch(float* scratch, int) override {
    w_pad_ = scratch;
    wt_pad_ = w_pad_ + static_cast<std::size_t>(g_.in) * g_.out_stride();
    dy_pad_ = w_pad_ + packed_floats();
    packed_version_ = 0;
  }

  void forward(const LayerData& d, const RunContext&) override {
    refresh_packed_weights();
    dense_forward(g_, d.rows, d.x, w_pad_, params_.value(b_id_), relu_, d.y);
  }

  void backward(const LayerData& d, const RunContext&) override {
    refresh_packed_weights();
    const std::size_t n = static_cast<std::size_t>(d.rows) * g_.out;
    if (relu_) relu_backward(n, d.y, d.dy, d.dy);
    dense_backward(g_, d.rows, d.x, wt_pad_, d.dy, dy_pad_, params_.grad(w_id_),
                   params_.grad(b_id_), d.dx);
  }

 private:
  std::size_t packed_floats() const {
    return static_cast<std::size_t>(g_.in) * g_.out_stride() +
           static_cast<std::size_t>(g_.out) * g_.in_stride();
  }
  void refresh_packed_weights() {
    if (packed_version_ == params_.version()) return;
    dense_pack_weights(g_, params_.value(w_id_), w_pad_, wt_pad_);
    packed_version_ = params_.version();
  }

  DenseGeometry g_;
  bool relu_;
  ParameterSet& params_;
  int w_id_ = -1, b_id_ = -1;
  float* w_pad_ = nullptr;
  float* wt_pad_ = nullptr;
  float* dy_pad_ = nullptr;
  std::uint64_t packed_version_ = 0;
};

}  // namespace

std::unique_ptr<Layer> make_dense_layer(std::string name, const Dims& in, int units, bool relu,
                                        ParameterSet& params) {
  if (in.image)
    fail(ErrorCode::kFormat, "dense needs a flat input, got " + in.str() + " (add flatten)");
  if (units <= 0) fail(ErrorCode::kFormat, "dense units must be positive");
  return std::make_unique<DenseLayer>(std::move(name), in, units, relu, params);
}

}  // namespace e2e::nn
