#include <cstring>

#include "core/base/error.hpp"
#include "core/nn/kernels/elementwise_kernels.hpp"
#include "core/nn/layers/layer_factory.hpp"
#include "core/nn/layers/row_layer.hpp"
#include "core/nn/tensor/random.hpp"

namespace e2e::nn {
namespace {

// Dropout while training, the identity when predicting or evaluating. Element i of row r has
// mask index r * size + i whichever thread computes it.
class DropoutLayer final : public RowLayer {
 public:
  DropoutLayer(std::string name, const Dims& in, double rate, int index)
      : RowLayer(std::move(name), in, in), rate_(rate), index_(index) {}

  void forward_rows(const LayerData& d, int begin, int end, int, const RunContext& ctx) override {
    const std::size_t n = in_dims().size(), at = n * begin;
    const std::size_t count = n * static_cast<std::size_t>(end - begin);
    if (ctx.training)
      dropout_forward(count, mask_seed(ctx), at, rate_, d.x + at, d.y + at);
    else
      std::memcpy(d.y + at, d.x + at, sizeof(float) * count);
  }

  void backward_rows(const LayerData& d, int begin, int end, int, const RunContext& ctx) override {
    if (d.dx == nullptr) return;
    const std::size_t n = in_dims().size(), at = n * begin;
    dropout_backward(n * static_cast<std::size_t>(end - begin), mask_seed(ctx), at, rate_,
                     d.dy + at, d.dx + at);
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
