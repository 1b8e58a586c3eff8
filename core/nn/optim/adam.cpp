#include "core/nn/optim/adam.hpp"

#include <cmath>

namespace e2e::nn {

void Adam::reset(std::size_t count) {
  m_.reset(count);
  v_.reset(count);
  steps_ = 0;
}

void Adam::step(const AdamConfig& c, float* values, const float* grads, std::size_t first) {
  ++steps_;
  const double t = static_cast<double>(steps_);
  const float lr_t = static_cast<float>(c.learning_rate * std::sqrt(1.0 - std::pow(c.beta2, t)) /
                                        (1.0 - std::pow(c.beta1, t)));
  const float b1 = static_cast<float>(c.beta1), b2 = static_cast<float>(c.beta2);
  const float one_b1 = static_cast<float>(1.0 - c.beta1),
              one_b2 = static_cast<float>(1.0 - c.beta2);
  const float eps = static_cast<float>(c.epsilon);
  float* m = m_.data();
  float* v = v_.data();
  const std::size_t n = m_.size();
  for (std::size_t i = first; i < n; ++i) {
    const float g = grads[i];
    m[i] = b1 * m[i] + one_b1 * g;
    v[i] = b2 * v[i] + one_b2 * g * g;
    values[i] -= lr_t * m[i] / (std::sqrt(v[i]) + eps);
  }
}

}  // namespace e2e::nn
