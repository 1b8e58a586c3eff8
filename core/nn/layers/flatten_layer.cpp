#include <cstring>

#include "core/nn/layers/layer_factory.hpp"
#include "core/nn/layers/row_layer.hpp"

namespace e2e::nn {
namespace {

// h x w x c rows become vectors in the same (h, w, c) order, as Keras's Flatten on channels-last
// images; a PyTorch model gets the same order with x.permute(0, 2, 3, 1).flatten(1).
class FlattenLayer final : public RowLayer {
 public:
  FlattenLayer(std::string name, const Dims& in)
      : RowLayer(std::move(name), in, Dims{1, 1, static_cast<int>(in.size()), false}) {}

  void forward_rows(const LayerData& d, int begin, int end, int, const RunContext&) override {
    const std::size_t n = in_dims().size();
    std::memcpy(d.y + begin * n, d.x + begin * n, sizeof(float) * n * (end - begin));
  }
  void backward_rows(const LayerData& d, int begin, int end, int, const RunContext&) override {
    if (d.dx == nullptr) return;
    const std::size_t n = in_dims().size();
    std::memcpy(d.dx + begin * n, d.dy + begin * n, sizeof(float) * n * (end - begin));
  }
};

}  // namespace

std::unique_ptr<Layer> make_flatten_layer(std::string name, const Dims& in) {
  return std::make_unique<FlattenLayer>(std::move(name), in);
}

}  // namespace e2e::nn
