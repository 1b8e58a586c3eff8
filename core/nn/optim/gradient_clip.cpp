#include "core/nn/optim/gradient_clip.hpp"

#include <cmath>

namespace e2e::nn {

double clip_by_global_norm(float* grads, std::size_t n, double max_norm) {
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double g = static_cast<double>(grads[i]);
    sum += g * g;
  }
  const double norm = std::sqrt(sum);
  if (max_norm > 0 && norm > max_norm) {
    const float scale = static_cast<float>(max_norm / norm);
    for (std::size_t i = 0; i < n; ++i) grads[i] *= scale;
  }
  return norm;
}

}  // namespace e2e::nn
