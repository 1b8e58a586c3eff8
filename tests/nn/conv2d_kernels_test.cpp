// conv2d backward against central differences (double), and the float kernels on every
// instruction set against the double ones at the paper's layer sizes.
#include "core/nn/kernels/conv2d_kernels.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "core/nn/kernels/cpu_isa.hpp"
#include "core/nn/kernels/gemm.hpp"
#include "tests/nn/gradient_check.hpp"
#include "tests/nn/isa_scope.hpp"

namespace e2e::nn {
namespace {

using testing::dot;
using testing::expect_gradient_matches;
using testing::numeric_gradient;
using testing::random_vector;

template <typename T>
struct ConvRun {
  ConvGeometry g;
  std::vector<T> w_kc, w_ck, scratch;
  explicit ConvRun(const ConvGeometry& geo)
      : g(geo),
        w_kc(static_cast<std::size_t>(geo.patch()) * geo.out_c_stride()),
        w_ck(conv_backward_weights_floats(geo)),
        scratch(conv_scratch_floats(geo)) {}

  // The kernels may read kGemmPad values past an image.
  static std::vector<T> padded(const std::vector<T>& x) {
    std::vector<T> p(x);
    p.resize(x.size() + kGemmPad, T(0));
    return p;
  }

  std::vector<T> forward(const std::vector<T>& x_in, const std::vector<T>& w,
                         const std::vector<T>& b, bool relu) {
    const std::vector<T> x = padded(x_in);
    conv_pack_forward_weights(g, w.data(), w_kc.data());
    std::vector<T> y(g.out_size());
    conv2d_forward(g, x.data(), w_kc.data(), b.data(), relu, y.data(), 0, g.out_h());
    return y;
  }
  // Gradients for dy; dw comes back unpadded.
  void backward(const std::vector<T>& x_in, const std::vector<T>& w, std::vector<T> dy,
                std::vector<T>& dx, std::vector<T>& dw, std::vector<T>& db,
                const std::vector<T>* relu_y = nullptr) {
    const std::vector<T> x = padded(x_in);
    conv_pack_backward_weights(g, w.data(), w_ck.data());
    std::vector<T> dw_pad(static_cast<std::size_t>(g.out_c) * g.patch_stride());
    db.assign(g.out_c, T(0));
    dx.assign(g.in_size(), T(0));
    conv2d_backward(g, x.data(), relu_y != nullptr ? relu_y->data() : nullptr, dy.data(),
                    dw_pad.data(), db.data(), dx.data(), w_ck.data(), scratch.data());
    dw.resize(static_cast<std::size_t>(g.out_c) * g.patch());
    for (int o = 0; o < g.out_c; ++o)
      for (int k = 0; k < g.patch(); ++k)
        dw[static_cast<std::size_t>(o) * g.patch() + k] =
            dw_pad[static_cast<std::size_t>(o) * g.patch_stride() + k];
  }
};

// The last geometry's 70 output rows of 2 pixels make the weight gradient's groups of output
// rows (about 128 pixels each) one of 64 rows and one of 6.
TEST(Conv2dKernels, BackwardMatchesCentralDifferences) {
  for (const ConvGeometry geo :
       {ConvGeometry{7, 9, 3, 4, 3, 2, 2, 1}, ConvGeometry{6, 6, 5, 18, 3, 3, 1, 1},
        ConvGeometry{9, 11, 2, 3, 5, 5, 2, 2}, ConvGeometry{8, 9, 12, 5, 3, 3, 2, 2},
        ConvGeometry{5, 6, 20, 17, 2, 2, 1, 1}, ConvGeometry{72, 4, 2, 3, 3, 3, 1, 1}}) {
    ConvRun<double> run(geo);
    std::vector<double> x = random_vector(geo.in_size(), 1);
    std::vector<double> w = random_vector(static_cast<std::size_t>(geo.out_c) * geo.patch(), 2);
    std::vector<double> b = random_vector(geo.out_c, 3);
    const std::vector<double> r = random_vector(geo.out_size(), 4);
    for (bool relu : {false, true}) {
      auto loss = [&] { return dot(r, run.forward(x, w, b, relu)); };
      const std::vector<double> y = run.forward(x, w, b, relu);
      std::vector<double> dx, dw, db;
      run.backward(x, w, r, dx, dw, db, relu ? &y : nullptr);
      const std::string tag = relu ? "conv+relu " : "conv ";
      expect_gradient_matches(dx, numeric_gradient(x, loss), tag + "dx");
      expect_gradient_matches(dw, numeric_gradient(w, loss), tag + "dw");
      expect_gradient_matches(db, numeric_gradient(b, loss), tag + "db");
    }
  }
}

TEST(Conv2dKernels, ForwardOverRowRangesEqualsWhole) {
  const ConvGeometry geo{53, 148, 24, 36, 5, 5, 2, 2};
  ConvRun<float> run(geo);
  std::vector<float> x(geo.in_size()), w(static_cast<std::size_t>(geo.out_c) * geo.patch());
  std::vector<float> b(geo.out_c);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = static_cast<float>((i * 37) % 101) / 101.f;
  for (std::size_t i = 0; i < w.size(); ++i) w[i] = static_cast<float>((i * 13) % 29) / 29.f - .5f;
  const std::vector<float> whole = run.forward(x, w, b, true);
  std::vector<float> parts(geo.out_size());
  for (int r0 = 0; r0 < geo.out_h(); r0 += 7)
    conv2d_forward(geo, x.data(), run.w_kc.data(), b.data(), true, parts.data(), r0,
                   std::min(geo.out_h(), r0 + 7));
  EXPECT_EQ(parts, whole);
}

// The paper's conv1 and conv2 sizes span many chunks, the row tails and the vector tails.
TEST(Conv2dKernels, FloatPathsMatchDouble) {
  for (const ConvGeometry geo :
       {ConvGeometry{110, 300, 3, 24, 5, 5, 2, 2}, ConvGeometry{25, 72, 36, 48, 5, 5, 2, 2},
        ConvGeometry{5, 16, 64, 64, 3, 3, 1, 1}}) {
    const std::vector<double> xd = random_vector(geo.in_size(), 5, -0.5, 0.5);
    const std::vector<double> wd =
        random_vector(static_cast<std::size_t>(geo.out_c) * geo.patch(), 6, -0.1, 0.1);
    const std::vector<double> bd = random_vector(geo.out_c, 7, -0.1, 0.1);
    const std::vector<double> dyd = random_vector(geo.out_size(), 8);
    ConvRun<double> ref(geo);
    const std::vector<double> yd = ref.forward(xd, wd, bd, false);
    std::vector<double> dxd, dwd, dbd;
    ref.backward(xd, wd, dyd, dxd, dwd, dbd);
    auto to_f = [](const std::vector<double>& v) { return std::vector<float>(v.begin(), v.end()); };
    auto max_rel = [](const std::vector<float>& got, const std::vector<double>& want) {
      double worst = 0, scale = 0;
      for (std::size_t i = 0; i < want.size(); ++i) {
        worst = std::max(worst, std::abs(double(got[i]) - want[i]));
        scale = std::max(scale, std::abs(want[i]));
      }
      return worst / scale;
    };
    for (Isa isa : {Isa::kPortable, Isa::kAvx2, Isa::kAvx512}) {
      if (!cpu_supports(isa)) continue;
      IsaScope scope(isa);
      ConvRun<float> run(geo);
      const std::vector<float> xf = to_f(xd), wf = to_f(wd), bf = to_f(bd), dyf = to_f(dyd);
      std::vector<float> dx, dw, db;
      const std::vector<float> y = run.forward(xf, wf, bf, false);
      run.backward(xf, wf, dyf, dx, dw, db);
      SCOPED_TRACE(std::string(isa_name(isa)) + " in_c " + std::to_string(geo.in_c));
      EXPECT_LT(max_rel(y, yd), 1e-5);
      EXPECT_LT(max_rel(dx, dxd), 1e-5);
      EXPECT_LT(max_rel(dw, dwd), 1e-5);
      EXPECT_LT(max_rel(db, dbd), 1e-5);
    }
  }
}

}  // namespace
}  // namespace e2e::nn
