#include <cstring>

#include "core/nn/layers/layer_factory.hpp"

namespace e2e::nn {
namespace {

// h x w x c rows become vectors in the same (h, w, c) order, as Keras's Flatten on channels-last
// images; a PyTorch model gets the same order with x.permute(0, 2, 3, 1).flatten(1).
class FlattenLayer final : public Layer {
 public:
  FlattenLayer(std::string name, const Dims& in)
      : Layer(std::move(name), in, Dims{1, 1, static_cast<int>(in.size()), false}) {}

  void forward(const LayerData& d, const RunContext&) override {
    std::memcpy(d.y, d.x, sizeof(float) * in_dims().size() * d.rows);
  }
  void backward(const LayerData& d, const RunContext&) override {
    if (d.dx != nullptr) std::memcpy(d.dx, d.dy, sizeof(float) * in_dims().size() * d.rows);
  }
};

}  // namespace

std::unique_ptr<Layer> make_flatten_layer(std::string name, const Dims& in) {
  return std::make_unique<FlattenLayer>(std::move(name), in);
}

}  // namespace e2e::nn
