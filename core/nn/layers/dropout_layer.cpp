#include <cstring>

#include "core/base/error.hpp"
#include "core/nn/kernels/elementwise_kernels.hpp"
#include "core/nn/layers/layer_factory.hpp"
#include "core/nn/tensor/random.hpp"

namespace e2e::nn {
namespace {

// Dropout while training, the identity when predicting or evaluating.
class DropoutLayer final : public Layer {
 public:
  DropoutLayer(std::string name, const Dims& in, double rate, int index)
      : Layer(std::move(name), in, in), rate_(rate), index_(index) {}

  void forward(const LayerData& d, const RunContext& ctx) override {
    const std::size_t n = in_dims().size() * d.rows;
    if (ctx.training)
      dropout_forward(n, mask_seed(ctx), 0, rate_, d.x, d.y);
    else
      std::memcpy(d.y, d.x, sizeof(float) * n);
  }

  void backward(const LayerData& d, const RunContext& ctx) override {
    if (d.dx == nullptr) return;
    dropout_backward(in_dims().size() * d.rows, mask_seed(ctx), 0, rate_, d.dy, d.dx);
  }

 private:
  std::uint64_t mask_seed(const RunContext& ctx) const {
    return hash_pair(hash_pair(ctx.seed, ctx.step), static_cast<std::uint64_t>(index_));
  }

  double rate_;
  int index_;
};

}  // namespace

std::unique_ptr<Layer> make_dropout_layer(std::string name, const Dims& in, double rate,
                                          int index) {
  if (!(rate >= 0.0 && rate < 1.0))
    fail(ErrorCode::kFormat, "dropout rate must be in [0, 1), got " + std::to_string(rate));
  return std::make_unique<DropoutLayer>(std::move(name), in, rate, index);
}

}  // namespace e2e::nn
