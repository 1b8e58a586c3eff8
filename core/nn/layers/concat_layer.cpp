#include <cstdint>
#include <cstring>
#include <limits>

#include "core/base/error.hpp"
#include "core/nn/layers/layer_factory.hpp"
#include "core/nn/layers/row_layer.hpp"

namespace e2e::nn {
namespace {

// Appends slices of the model's vector inputs (measurements, command) to each row.
class ConcatLayer final : public RowLayer {
 public:
  ConcatLayer(std::string name, const Dims& in, const Dims& out, std::vector<FeatureSlice> slices)
      : RowLayer(std::move(name), in, out), slices_(std::move(slices)) {}

  void forward_rows(const LayerData& d, int begin, int end, int, const RunContext& ctx) override {
    const std::size_t in = in_dims().size(), out = out_dims().size();
    for (int r = begin; r < end; ++r) {
      float* y = d.y + r * out;
      std::memcpy(y, d.x + r * in, sizeof(float) * in);
      std::size_t at = in;
      const float* f = ctx.features + static_cast<std::size_t>(r) * ctx.feature_stride;
      for (const FeatureSlice& s : slices_) {
        std::memcpy(y + at, f + s.offset, sizeof(float) * s.size);
        at += s.size;
      }
    }
  }

  void backward_rows(const LayerData& d, int begin, int end, int, const RunContext&) override {
    if (d.dx == nullptr) return;
    const std::size_t in = in_dims().size(), out = out_dims().size();
    for (int r = begin; r < end; ++r)
      std::memcpy(d.dx + r * in, d.dy + r * out, sizeof(float) * in);
  }

 private:
  std::vector<FeatureSlice> slices_;
};

}  // namespace

std::unique_ptr<Layer> make_concat_layer(std::string name, const Dims& in,
                                         std::vector<FeatureSlice> slices) {
  if (in.image)
    fail(ErrorCode::kFormat,
         "concat needs a flat input, got " + in.str() + " (add flatten before it)");
  // In 64 bits: a flattened image near INT_MAX values and the inputs would overflow an int.
  std::int64_t size = in.c;
  for (const FeatureSlice& s : slices) size += s.size;
  if (size > std::numeric_limits<int>::max())
    fail(ErrorCode::kFormat, "concat gives " + std::to_string(size) + " values, more than " +
                                 std::to_string(std::numeric_limits<int>::max()));
  return std::make_unique<ConcatLayer>(
      std::move(name), in, Dims{1, 1, static_cast<int>(size), false}, std::move(slices));
}

}  // namespace e2e::nn
