#include "core/nn/kernels/elementwise_kernels.hpp"
#include "core/nn/layers/layer_factory.hpp"
#include "core/nn/layers/row_layer.hpp"

namespace e2e::nn {
namespace {

class NormaliseLayer final : public RowLayer {
 public:
  NormaliseLayer(std::string name, const Dims& in) : RowLayer(std::move(name), in, in) {}

  bool reads_bytes() const override { return true; }

  void forward_rows(const LayerData& d, int begin, int end, int, const RunContext&) override {
    const std::size_t n = in_dims().size(), count = n * static_cast<std::size_t>(end - begin);
    if (d.x_bytes != nullptr)
      normalise_forward(count, d.x_bytes + begin * n, d.y + begin * n);
    else
      normalise_forward(count, d.x + begin * n, d.y + begin * n);
  }

  void backward_rows(const LayerData& d, int begin, int end, int, const RunContext&) override {
    if (d.dx == nullptr) return;
    const std::size_t n = in_dims().size();
    normalise_backward(n * static_cast<std::size_t>(end - begin), d.dy + begin * n,
                       d.dx + begin * n);
  }
};

}  // namespace

std::unique_ptr<Layer> make_normalise_layer(std::string name, const Dims& in) {
  return std::make_unique<NormaliseLayer>(std::move(name), in);
}

}  // namespace e2e::nn
