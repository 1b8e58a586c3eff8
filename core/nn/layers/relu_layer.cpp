#include "core/nn/kernels/elementwise_kernels.hpp"
#include "core/nn/layers/layer_factory.hpp"
#include "core/nn/layers/row_layer.hpp"

namespace e2e::nn {
namespace {

// A ReLU on its own; conv and dense apply theirs inside the GEMM instead ("relu" in the spec).
class ReluLayer final : public RowLayer {
 public:
  ReluLayer(std::string name, const Dims& in) : RowLayer(std::move(name), in, in) {}

  void forward_rows(const LayerData& d, int begin, int end, int, const RunContext&) override {
    const std::size_t n = in_dims().size();
    relu_forward(n * static_cast<std::size_t>(end - begin), d.x + begin * n, d.y + begin * n);
  }
  void backward_rows(const LayerData& d, int begin, int end, int, const RunContext&) override {
    if (d.dx == nullptr) return;
    const std::size_t n = in_dims().size();
    relu_backward(n * static_cast<std::size_t>(end - begin), d.y + begin * n, d.dy + begin * n,
                  d.dx + begin * n);
  }
};

}  // namespace

std::unique_ptr<Layer> make_relu_layer(std::string name, const Dims& in) {
  return std::make_unique<ReluLayer>(std::move(name), in);
}

}  // namespace e2e::nn
