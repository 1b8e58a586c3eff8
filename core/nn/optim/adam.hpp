#pragma once
// Adam as Keras implements it (the paper trained with Keras): epsilon is added to sqrt(v) before
// the bias correction is applied to the step size,
//   lr_t = lr * sqrt(1 - beta2^t) / (1 - beta1^t),   p -= lr_t * m / (sqrt(v) + eps),
// whereas PyTorch adds eps to sqrt(v / (1 - beta2^t)). The two agree when eps is negligible;
// the PyTorch reference script implements this form so the parity test compares like with like.
#include <cstddef>
#include <cstdint>

#include "core/nn/tensor/aligned_buffer.hpp"

namespace e2e::nn {

struct AdamConfig {
  double learning_rate = 1e-3;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double epsilon = 1e-7;
};

class Adam {
 public:
  // Forgets all moments; `count` is the number of parameters.
  void reset(std::size_t count);
  // One step on every parameter from `first` on (those before it, and their moments, are left
  // as they are: a frozen part of the model).
  void step(const AdamConfig& config, float* values, const float* grads, std::size_t first = 0);

  std::uint64_t steps() const noexcept { return steps_; }
  void set_steps(std::uint64_t steps) noexcept { steps_ = steps; }
  float* first_moment() noexcept { return m_.data(); }
  float* second_moment() noexcept { return v_.data(); }
  const float* first_moment() const noexcept { return m_.data(); }
  const float* second_moment() const noexcept { return v_.data(); }
  std::size_t size() const noexcept { return m_.size(); }

 private:
  AlignedBuffer<float> m_, v_;
  std::uint64_t steps_ = 0;
};

}  // namespace e2e::nn
