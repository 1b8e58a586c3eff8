#include "core/base/error.hpp"
#include "core/nn/kernels/elementwise_kernels.hpp"
#include "core/nn/layers/layer_factory.hpp"
#include "core/nn/layers/row_layer.hpp"

namespace e2e::nn {
namespace {

class CropLayer final : public RowLayer {
 public:
  CropLayer(std::string name, const Dims& in, const Dims& out, const CropGeometry& g,
            bool normalise)
      : RowLayer(std::move(name), in, out), g_(g), normalise_(normalise) {}

  bool reads_bytes() const override { return true; }

  void forward_rows(const LayerData& d, int begin, int end, int, const RunContext&) override {
    const std::size_t in = g_.in_size(), out = g_.out_size();
    for (int r = begin; r < end; ++r) {
      if (d.x_bytes != nullptr)
        crop_forward(g_, d.x_bytes + r * in, d.y + r * out, normalise_);
      else
        crop_forward(g_, d.x + r * in, d.y + r * out, normalise_);
    }
  }

  void backward_rows(const LayerData& d, int begin, int end, int, const RunContext&) override {
    if (d.dx == nullptr) return;
    for (int r = begin; r < end; ++r)
      crop_backward(g_, d.dy + r * g_.out_size(), d.dx + r * g_.in_size(), normalise_);
  }

 private:
  CropGeometry g_;
  bool normalise_;
};

}  // namespace

std::unique_ptr<Layer> make_crop_layer(std::string name, const Dims& in, const CropSettings& s) {
  if (!in.image) fail(ErrorCode::kFormat, "crop needs an image input, got " + in.str());
  if (s.top < 0 || s.bottom < 0 || s.left < 0 || s.right < 0)
    fail(ErrorCode::kFormat, "crop margins must not be negative");
  const CropGeometry g{in.h, in.w, in.c, s.top, s.bottom, s.left, s.right};
  if (g.out_h() <= 0 || g.out_w() <= 0)
    fail(ErrorCode::kFormat, "crop removes the whole " + in.str() + " image");
  return std::make_unique<CropLayer>(std::move(name), in, Dims{g.out_h(), g.out_w(), in.c, true}, g,
                                     s.normalise);
}

}  // namespace e2e::nn
