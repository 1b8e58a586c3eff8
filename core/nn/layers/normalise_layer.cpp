#include "core/nn/kernels/elementwise_kernels.hpp"
#include "core/nn/layers/layer_factory.hpp"
#include "core/nn/layers/parallel_rows.hpp"

namespace e2e::nn {
namespace {

class NormaliseLayer final : public Layer {
 public:
  NormaliseLayer(std::string name, const Dims& in) : Layer(std::move(name), in, in) {}

  bool reads_bytes() const override { return true; }

  void forward(const LayerData& d, const RunContext& ctx) override {
    const std::size_t n = in_dims().size();
    parallel_ranges(ctx.threads, d.rows, [&](int, int begin, int end) {
      const std::size_t count = n * static_cast<std::size_t>(end - begin);
      if (d.x_bytes != nullptr)
        normalise_forward(count, d.x_bytes + begin * n, d.y + begin * n);
      else
        normalise_forward(count, d.x + begin * n, d.y + begin * n);
    });
  }

  void backward(const LayerData& d, const RunContext&) override {
    if (d.dx != nullptr) normalise_backward(in_dims().size() * d.rows, d.dy, d.dx);
  }
};

}  // namespace

std::unique_ptr<Layer> make_normalise_layer(std::string name, const Dims& in) {
  return std::make_unique<NormaliseLayer>(std::move(name), in);
}

}  // namespace e2e::nn
