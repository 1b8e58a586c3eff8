#pragma once
// Central differences in double precision: the reference every backward pass is checked against.
// A layer's output y is reduced to the scalar sum(r * y) with a fixed random r, so the analytic
// input gradient is the layer's backward applied to dy = r.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace e2e::nn::testing {

inline std::vector<double> random_vector(std::size_t n, std::uint32_t seed, double lo = -1.0,
                                         double hi = 1.0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<double> v(n);
  for (auto& x : v) x = u(rng);
  return v;
}

inline double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

// d loss / d x_i by central differences, each coordinate perturbed in place and restored.
inline std::vector<double> numeric_gradient(std::vector<double>& x,
                                            const std::function<double()>& loss, double h = 1e-5) {
  std::vector<double> g(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double keep = x[i];
    x[i] = keep + h;
    const double up = loss();
    x[i] = keep - h;
    const double down = loss();
    x[i] = keep;
    g[i] = (up - down) / (2 * h);
  }
  return g;
}

// max |analytic - numeric| / max |numeric| under tol, naming the tensor on failure.
inline void expect_gradient_matches(const std::vector<double>& analytic,
                                    const std::vector<double>& numeric, const std::string& what,
                                    double tol = 1e-6) {
  ASSERT_EQ(analytic.size(), numeric.size()) << what;
  double worst = 0, scale = 0;
  std::size_t at = 0;
  for (std::size_t i = 0; i < numeric.size(); ++i) {
    scale = std::max(scale, std::abs(numeric[i]));
    const double d = std::abs(analytic[i] - numeric[i]);
    if (d > worst) worst = d, at = i;
  }
  ASSERT_GT(scale, 0.0) << what << ": the gradient is identically zero, the check proves nothing";
  EXPECT_LT(worst / scale, tol) << what << ": element " << at << " analytic " << analytic[at]
                                << " numeric " << numeric[at];
}

}  // namespace e2e::nn::testing
