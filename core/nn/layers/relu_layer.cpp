#include "core/nn/kernels/elementwise_kernels.hpp"
#include "core/nn/layers/layer_factory.hpp"

namespace e2e::nn {
namespace {

// A ReLU on its own; conv and dense apply theirs inside the GEMM instead ("relu" in the spec).
class ReluLayer final : public Layer {
 public:
  ReluLayer(std::string name, const Dims& in) : Layer(std::move(name), in, in) {}

  void forward(const LayerData& d, const RunContext&) override {
    relu_forward(in_dims().size() * d.rows, d.x, d.y);
  }
  void backward(const LayerData& d, const RunContext&) override {
    if (d.dx != nullptr) relu_backward(in_dims().size() * d.rows, d.y, d.dy, d.dx);
  }
};

}  // namespace

std::unique_ptr<Layer> make_relu_layer(std::string name, const Dims& in) {
  return std::make_unique<ReluLayer>(std::move(name), in);
}

}  // namespace e2e::nn
