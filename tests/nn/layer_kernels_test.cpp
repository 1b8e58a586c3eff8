// Backward passes of dense, LSTM, crop, normalise, ReLU, dropout and the MSE loss against central
// differences in double precision.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "core/nn/kernels/dense_kernels.hpp"
#include "core/nn/kernels/elementwise_kernels.hpp"
#include "core/nn/kernels/gemm.hpp"
#include "core/nn/kernels/lstm_kernels.hpp"
#include "core/nn/optim/mse_loss.hpp"
#include "tests/nn/gradient_check.hpp"

namespace e2e::nn {
namespace {

using testing::dot;
using testing::expect_gradient_matches;
using testing::numeric_gradient;
using testing::random_vector;
using Vec = std::vector<double>;

TEST(DenseKernels, BackwardMatchesCentralDifferences) {
  for (bool relu : {false, true}) {
    const DenseGeometry g{7, 19};
    const int rows = 3;
    Vec x = random_vector(rows * g.in, 1), w = random_vector(g.in * g.out, 2);
    Vec b = random_vector(g.out, 3);
    const Vec r = random_vector(rows * g.out, 4);
    Vec w_pad(static_cast<std::size_t>(g.in) * g.out_stride());
    Vec wt_pad(static_cast<std::size_t>(g.out) * g.in_stride());
    auto forward = [&] {
      dense_pack_weights(g, w.data(), w_pad.data(), wt_pad.data());
      Vec y(rows * g.out);
      dense_forward(g, rows, x.data(), w_pad.data(), b.data(), relu, y.data());
      return y;
    };
    auto loss = [&] { return dot(r, forward()); };
    const Vec y = forward();
    Vec dy(rows * g.out), dy_pad(static_cast<std::size_t>(rows) * g.out_stride());
    relu_backward(dy.size(), relu ? y.data() : r.data(), r.data(), dy.data());
    if (!relu) dy = r;
    Vec dx(rows * g.in), dw(g.in * g.out), db(g.out);
    dense_backward(g, rows, x.data(), wt_pad.data(), dy.data(), dy_pad.data(), dw.data(), db.data(),
                   dx.data());
    expect_gradient_matches(dx, numeric_gradient(x, loss), "dense dx");
    expect_gradient_matches(dw, numeric_gradient(w, loss), "dense dw");
    expect_gradient_matches(db, numeric_gradient(b, loss), "dense db");
  }
}

TEST(LstmKernels, BackwardThroughTimeMatchesCentralDifferences) {
  const LstmGeometry g{2, 4, 5, 3};
  Vec x = random_vector(g.rows() * g.in, 1), w_ih = random_vector(g.in * g.gates(), 2, -.6, .6);
  Vec w_hh = random_vector(g.units * g.gates(), 3, -.6, .6), b = random_vector(g.gates(), 4);
  const Vec r = random_vector(g.batch * g.units, 5);
  const std::size_t gs = g.gate_stride();
  Vec w_ih_pad(g.in * gs), w_iht_pad(static_cast<std::size_t>(g.gates()) * g.in_stride());
  Vec gates(g.rows() * gs), cells(g.rows() * g.units), hidden(g.rows() * g.units);
  const LstmTrace<double> trace{gates.data(), cells.data(), hidden.data()};
  auto forward = [&] {
    lstm_pack_weights(g, w_ih.data(), w_ih_pad.data(), w_iht_pad.data());
    Vec y(g.batch * g.units);
    lstm_forward(g, x.data(), w_ih_pad.data(), w_hh.data(), b.data(), trace, y.data());
    return y;
  };
  auto loss = [&] { return dot(r, forward()); };
  forward();
  Vec dz(g.rows() * gs), dh(g.batch * g.units), dc(g.batch * g.units);
  Vec dx(g.rows() * g.in), dw_ih(w_ih.size()), dw_hh(w_hh.size()), db(b.size());
  lstm_backward(g, x.data(), w_iht_pad.data(), w_hh.data(), trace, r.data(), dz.data(), dh.data(),
                dc.data(), dw_ih.data(), dw_hh.data(), db.data(), dx.data());
  expect_gradient_matches(dx, numeric_gradient(x, loss), "lstm dx");
  expect_gradient_matches(dw_ih, numeric_gradient(w_ih, loss), "lstm dw_ih");
  expect_gradient_matches(dw_hh, numeric_gradient(w_hh, loss), "lstm dw_hh");
  expect_gradient_matches(db, numeric_gradient(b, loss), "lstm db");
}

TEST(ElementwiseKernels, CropBackwardMatchesCentralDifferences) {
  const CropGeometry g{6, 7, 2, 2, 1, 1, 3};
  Vec x = random_vector(g.in_size(), 1);
  const Vec r = random_vector(g.out_size(), 2);
  auto loss = [&] {
    Vec y(g.out_size());
    crop_forward(g, x.data(), y.data());
    return dot(r, y);
  };
  Vec dx(g.in_size());
  crop_backward(g, r.data(), dx.data());
  expect_gradient_matches(dx, numeric_gradient(x, loss), "crop dx");
}

TEST(ElementwiseKernels, CropOfBytesKeepsTheWindow) {
  const CropGeometry g{4, 3, 1, 2, 0, 1, 0};
  const std::vector<std::uint8_t> x{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
  std::vector<float> y(g.out_size());
  crop_forward(g, x.data(), y.data());
  EXPECT_EQ(y, (std::vector<float>{7, 8, 10, 11}));
}

TEST(ElementwiseKernels, NormaliseMapsBytesAndBackwardMatches) {
  const std::vector<std::uint8_t> bytes{0, 255, 51};
  std::vector<float> y(3);
  normalise_forward(3, bytes.data(), y.data());
  EXPECT_FLOAT_EQ(y[0], -0.5f);
  EXPECT_FLOAT_EQ(y[1], 0.5f);
  EXPECT_FLOAT_EQ(y[2], -0.3f);
  Vec x = random_vector(10, 1, 0, 255);
  const Vec r = random_vector(10, 2);
  auto loss = [&] {
    Vec out(10);
    normalise_forward(10, x.data(), out.data());
    return dot(r, out);
  };
  Vec dx(10);
  normalise_backward(10, r.data(), dx.data());
  expect_gradient_matches(dx, numeric_gradient(x, loss), "normalise dx");
}

TEST(ElementwiseKernels, ReluBackwardMatchesCentralDifferences) {
  Vec x = random_vector(50, 1);
  for (auto& v : x)
    if (std::abs(v) < 1e-3) v = 0.5;  // keep the kink out of reach of the difference step
  const Vec r = random_vector(50, 2);
  auto loss = [&] {
    Vec y(50);
    relu_forward(50, x.data(), y.data());
    return dot(r, y);
  };
  Vec y(50), dx(50);
  relu_forward(50, x.data(), y.data());
  relu_backward(50, y.data(), r.data(), dx.data());
  expect_gradient_matches(dx, numeric_gradient(x, loss), "relu dx");
}

TEST(ElementwiseKernels, DropoutBackwardMatchesAndKeepsTheRate) {
  Vec x = random_vector(4000, 1);
  const Vec r = random_vector(4000, 2);
  const double rate = 0.3;
  auto loss = [&] {
    Vec y(4000);
    dropout_forward(4000, 99, 1000, rate, x.data(), y.data());
    return dot(r, y);
  };
  Vec dx(4000);
  dropout_backward(4000, 99, 1000, rate, r.data(), dx.data());
  expect_gradient_matches(dx, numeric_gradient(x, loss), "dropout dx");
  int kept = 0;
  for (int i = 0; i < 4000; ++i) kept += dropout_keeps(99, 1000 + i, rate);
  EXPECT_NEAR(kept / 4000.0, 0.7, 0.03);
}

TEST(MseLoss, WeightedGradientMatchesCentralDifferences) {
  const int rows = 4, outputs = 3;
  Vec y = random_vector(rows * outputs, 1);
  const Vec t = random_vector(rows * outputs, 2), w{1.0, 0.5, 2.0};
  auto loss = [&] {
    return mse_loss<double>(rows, outputs, y.data(), t.data(), w.data(), nullptr);
  };
  Vec dy(rows * outputs);
  const double l = mse_loss(rows, outputs, y.data(), t.data(), w.data(), dy.data());
  double want = 0;
  for (int i = 0; i < rows * outputs; ++i) want += w[i % 3] * (y[i] - t[i]) * (y[i] - t[i]);
  EXPECT_NEAR(l, want / (rows * outputs), 1e-12);
  expect_gradient_matches(dy, numeric_gradient(y, loss), "mse dy");
}

}  // namespace
}  // namespace e2e::nn
