// Adam with Keras's epsilon placement and clipping by the global norm, against hand-worked steps.
#include <gtest/gtest.h>

#include <cmath>

#include "core/nn/optim/adam.hpp"
#include "core/nn/optim/gradient_clip.hpp"

namespace e2e::nn {
namespace {

TEST(Adam, FollowsKerasUpdateRule) {
  Adam adam;
  adam.reset(2);
  float w[2] = {1.0f, -2.0f};
  const float g[2] = {0.5f, 1e-9f};
  const AdamConfig c;
  double m[2] = {0, 0}, v[2] = {0, 0}, want[2] = {1.0, -2.0};
  for (int t = 1; t <= 3; ++t) {
    adam.step(c, w, g);
    const double lr_t =
        c.learning_rate * std::sqrt(1 - std::pow(c.beta2, t)) / (1 - std::pow(c.beta1, t));
    for (int i = 0; i < 2; ++i) {
      const double gi = static_cast<double>(g[i]);
      m[i] = c.beta1 * m[i] + (1 - c.beta1) * gi;
      v[i] = c.beta2 * v[i] + (1 - c.beta2) * gi * gi;
      want[i] -= lr_t * m[i] / (std::sqrt(v[i]) + c.epsilon);
      EXPECT_NEAR(w[i], want[i], 1e-6) << "step " << t << " element " << i;
    }
  }
  EXPECT_EQ(adam.steps(), 3u);
  // With Keras's placement a 1e-9 gradient moves far less than lr; PyTorch's would move ~lr/3.
  EXPECT_LT(std::abs(w[1] + 2.0f), 1e-4f);
}

TEST(GradientClip, ScalesOnlyAboveTheBound) {
  float g[2] = {3, 4};
  EXPECT_DOUBLE_EQ(clip_by_global_norm(g, 2, 10), 5.0);
  EXPECT_EQ(g[0], 3);
  EXPECT_DOUBLE_EQ(clip_by_global_norm(g, 2, 1), 5.0);
  EXPECT_FLOAT_EQ(g[0], 0.6f);
  EXPECT_FLOAT_EQ(g[1], 0.8f);
  float h[1] = {100};
  clip_by_global_norm(h, 1, 0);
  EXPECT_EQ(h[0], 100);
}

}  // namespace
}  // namespace e2e::nn
