// Flatten and concat move values without arithmetic: their backward passes are checked against
// central differences of sum(r * y), which is exact for such linear maps even in float.
#include <gtest/gtest.h>

#include <vector>

#include "core/nn/layers/layer_factory.hpp"

namespace e2e::nn {
namespace {

// d sum(r * forward(x)) / dx by central differences, and the layer's backward for dy = r.
void check_copy_layer(Layer& layer, int rows, const RunContext& ctx) {
  const std::size_t in = layer.in_dims().size() * rows, out = layer.out_dims().size() * rows;
  std::vector<float> x(in), y(out), r(out), dx(in), dy(out);
  for (std::size_t i = 0; i < in; ++i) x[i] = static_cast<float>(i % 13) * 0.25f - 1.0f;
  for (std::size_t i = 0; i < out; ++i) r[i] = static_cast<float>(i % 7) - 3.0f;
  auto loss = [&] {
    LayerData d;
    d.x = x.data(), d.y = y.data(), d.rows = rows;
    layer.forward(d, ctx);
    double s = 0;
    for (std::size_t i = 0; i < out; ++i) s += double(r[i]) * double(y[i]);
    return s;
  };
  loss();
  dy = r;
  LayerData d;
  d.x = x.data(), d.y = y.data(), d.dy = dy.data(), d.dx = dx.data(), d.rows = rows;
  layer.backward(d, ctx);
  for (std::size_t i = 0; i < in; ++i) {
    const float keep = x[i];
    x[i] = keep + 0.5f;
    const double up = loss();
    x[i] = keep - 0.5f;
    const double down = loss();
    x[i] = keep;
    ASSERT_NEAR(dx[i], (up - down) / 1.0, 1e-4) << layer.name() << " element " << i;
  }
}

TEST(CopyLayers, FlattenBackwardMatchesCentralDifferences) {
  auto layer = make_flatten_layer("flatten", Dims{2, 3, 4, true});
  EXPECT_EQ(layer->out_dims().str(), "[24]");
  check_copy_layer(*layer, 3, RunContext{});
}

TEST(CopyLayers, ConcatBackwardMatchesCentralDifferencesAndAppendsFeatures) {
  auto layer = make_concat_layer("concat", Dims{1, 1, 5, false}, {{4, 2}, {0, 3}});
  EXPECT_EQ(layer->out_dims().str(), "[10]");
  const std::vector<float> features{0, 1, 2, 3, 4, 5, 10, 11, 12, 13, 14, 15};
  RunContext ctx;
  ctx.features = features.data();
  ctx.feature_stride = 6;
  check_copy_layer(*layer, 2, ctx);
  std::vector<float> x(10, 9.0f), y(20);
  LayerData d;
  d.x = x.data(), d.y = y.data(), d.rows = 2;
  layer->forward(d, ctx);
  EXPECT_EQ(std::vector<float>(y.begin() + 5, y.begin() + 10), (std::vector<float>{4, 5, 0, 1, 2}));
  EXPECT_EQ(std::vector<float>(y.begin() + 15, y.end()), (std::vector<float>{14, 15, 10, 11, 12}));
}

}  // namespace
}  // namespace e2e::nn
