#include "core/nn/optim/mse_loss.hpp"

namespace e2e::nn {

template <typename T>
double mse_loss(int rows, int outputs, const T* y, const T* target, const T* weights, T* dy) {
  const double count = static_cast<double>(rows) * outputs;
  double sum = 0;
  for (int r = 0; r < rows; ++r)
    for (int o = 0; o < outputs; ++o) {
      const std::size_t i = static_cast<std::size_t>(r) * outputs + o;
      const double diff = static_cast<double>(y[i]) - static_cast<double>(target[i]);
      sum += static_cast<double>(weights[o]) * diff * diff;
      if (dy != nullptr)
        dy[i] = static_cast<T>(2.0 * static_cast<double>(weights[o]) * diff / count);
    }
  return sum / count;
}

template double mse_loss<float>(int, int, const float*, const float*, const float*, float*);
template double mse_loss<double>(int, int, const double*, const double*, const double*, double*);

}  // namespace e2e::nn
