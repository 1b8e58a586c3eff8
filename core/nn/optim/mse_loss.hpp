#pragma once
// Mean squared error with a weight per output:
//   loss = sum_{r, o} w_o (y_ro - t_ro)^2 / (rows * outputs)
// which with unit weights is PyTorch's MSELoss() and Keras's "mse". Accumulated in double.
#include <cstddef>

namespace e2e::nn {

// Returns the loss; writes dloss/dy into dy unless it is null.
template <typename T>
double mse_loss(int rows, int outputs, const T* y, const T* target, const T* weights, T* dy);

}  // namespace e2e::nn
