#pragma once
// Clipping by the global L2 norm of all gradients, as tf.clip_by_global_norm: when the norm
// exceeds max_norm every gradient is scaled by max_norm / norm. Returns the norm before clipping.
#include <cstddef>

namespace e2e::nn {

double clip_by_global_norm(float* grads, std::size_t n, double max_norm);

}  // namespace e2e::nn
