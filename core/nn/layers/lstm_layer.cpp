#include "core/base/error.hpp"
#include "core/nn/kernels/lstm_kernels.hpp"
#include "core/nn/layers/layer_factory.hpp"

namespace e2e::nn {
namespace {

// An LSTM over each sample's `steps` rows; its output is the last hidden state, one row per
// sample. Exported as PyTorch's nn.LSTM(batch_first=True) parameters, bias_hh as zeros.
class LstmLayer final : public Layer {
 public:
  LstmLayer(std::string name, const Dims& in, int units, int steps, ParameterSet& params)
      : Layer(std::move(name), in, Dims{1, 1, units, false}), steps_(steps), params_(params) {
    ParameterInfo wi;
    wi.name = this->name() + ".weight_ih";
    wi.shape = {in.c, 4 * units};
    wi.export_axes = {1, 0};
    wi.init = InitKind::kGlorotUniform;
    wi.fan_in = in.c;
    wi.fan_out = 4.0 * units;
    wi_id_ = params.add(std::move(wi));
    ParameterInfo wh;
    wh.name = this->name() + ".weight_hh";
    wh.shape = {units, 4 * units};
    wh.export_axes = {1, 0};
    wh.init = InitKind::kOrthogonal;
    wh_id_ = params.add(std::move(wh));
    ParameterInfo b;
    b.name = this->name() + ".bias_ih";
    b.shape = {4 * units};
    b.zero_twin = this->name() + ".bias_hh";
    b.init = InitKind::kLstmBias;
    b_id_ = params.add(std::move(b));
  }

  bool has_parameters() const override { return true; }
  int output_rows(int rows) const override { return rows / steps_; }
  // Every step's input and recurrent products into the four gates.
  double multiply_adds(int rows) const override {
    return static_cast<double>(rows) * (in_dims().c + out_dims().c) * 4.0 * out_dims().c;
  }

  std::size_t scratch_floats(int max_rows, int) const override {
    const LstmGeometry g = geometry(max_rows);
    const std::size_t rows = static_cast<std::size_t>(g.rows());
    return packed_floats() + 2 * rows * g.gate_stride() + 2 * rows * g.units +
           2 * static_cast<std::size_t>(g.batch) * g.units;
  }

  void set_scratch(float* scratch, int max_rows) override {
    scratch_ = scratch;
    capacity_rows_ = static_cast<std::size_t>(max_rows);
    packed_version_ = 0;
  }

  void forward(const LayerData& d, const RunContext&) override {
    const LstmGeometry g = geometry(d.rows);
    refresh_packed_weights(g);
    lstm_forward(g, d.x, w_ih_pad_, params_.value(wh_id_), params_.value(b_id_), trace(g), d.y);
  }

  void backward(const LayerData& d, const RunContext&) override {
    const LstmGeometry g = geometry(d.rows);
    refresh_packed_weights(g);
    // After the trace: dz (rows x gate_stride), then dh and dc (batch x units each).
    float* dz = trace(g).hidden + capacity_rows_ * g.units;
    float* dh = dz + capacity_rows_ * g.gate_stride();
    float* dc = dh + capacity_rows_ / steps_ * g.units;
    lstm_backward(g, d.x, w_iht_pad_, params_.value(wh_id_), trace(g), d.dy, dz, dh, dc,
                  params_.grad(wi_id_), params_.grad(wh_id_), params_.grad(b_id_), d.dx);
  }

 private:
  LstmGeometry geometry(int rows) const {
    return LstmGeometry{rows / steps_, steps_, in_dims().c, out_dims().c};
  }
  std::size_t packed_floats() const {
    const LstmGeometry g = geometry(0);
    return static_cast<std::size_t>(g.in) * g.gate_stride() +
           static_cast<std::size_t>(g.gates()) * g.in_stride();
  }
  // The trace buffers are laid out for the largest batch; a smaller one uses their beginning.
  LstmTrace<float> trace(const LstmGeometry& g) const {
    float* gates = scratch_ + packed_floats();
    float* cells = gates + capacity_rows_ * g.gate_stride();
    float* hidden = cells + capacity_rows_ * g.units;
    return {gates, cells, hidden};
  }
  void refresh_packed_weights(const LstmGeometry& g) {
    w_ih_pad_ = scratch_;
    w_iht_pad_ = scratch_ + static_cast<std::size_t>(g.in) * g.gate_stride();
    if (packed_version_ == params_.version()) return;
    lstm_pack_weights(g, params_.value(wi_id_), w_ih_pad_, w_iht_pad_);
    packed_version_ = params_.version();
  }

  int steps_;
  ParameterSet& params_;
  int wi_id_ = -1, wh_id_ = -1, b_id_ = -1;
  float* scratch_ = nullptr;
  float* w_ih_pad_ = nullptr;
  float* w_iht_pad_ = nullptr;
  std::size_t capacity_rows_ = 0;
  std::uint64_t packed_version_ = 0;
};

}  // namespace

std::unique_ptr<Layer> make_lstm_layer(std::string name, const Dims& in, int units, int steps,
                                       ParameterSet& params) {
  if (in.image)
    fail(ErrorCode::kFormat, "lstm needs a flat input, got " + in.str() + " (add flatten)");
  if (units <= 0) fail(ErrorCode::kFormat, "lstm units must be positive");
  return std::make_unique<LstmLayer>(std::move(name), in, units, steps, params);
}

}  // namespace e2e::nn
