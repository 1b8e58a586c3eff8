#include "core/nn/kernels/elementwise_kernels.hpp"

#include <algorithm>
#include <cstring>

#include "core/nn/tensor/random.hpp"

namespace e2e::nn {

template <typename In, typename T>
void normalise_forward(std::size_t n, const In* x, T* y) {
  for (std::size_t i = 0; i < n; ++i) y[i] = static_cast<T>(x[i]) / T(255) - T(0.5);
}

template <typename T>
void normalise_backward(std::size_t n, const T* dy, T* dx) {
  for (std::size_t i = 0; i < n; ++i) dx[i] = dy[i] / T(255);
}

template <typename In, typename T>
void crop_forward(const CropGeometry& g, const In* x, T* y, bool normalise) {
  const std::size_t run = static_cast<std::size_t>(g.out_w()) * g.channels;
  for (int r = 0; r < g.out_h(); ++r) {
    const In* src = x + (static_cast<std::size_t>(r + g.top) * g.in_w + g.left) * g.channels;
    T* dst = y + r * run;
    if (normalise)
      normalise_forward(run, src, dst);
    else
      for (std::size_t e = 0; e < run; ++e) dst[e] = static_cast<T>(src[e]);
  }
}

template <typename T>
void crop_backward(const CropGeometry& g, const T* dy, T* dx, bool normalise) {
  std::fill(dx, dx + g.in_size(), T(0));
  const std::size_t run = static_cast<std::size_t>(g.out_w()) * g.channels;
  for (int r = 0; r < g.out_h(); ++r) {
    T* dst = dx + (static_cast<std::size_t>(r + g.top) * g.in_w + g.left) * g.channels;
    if (normalise)
      normalise_backward(run, dy + r * run, dst);
    else
      std::memcpy(dst, dy + r * run, sizeof(T) * run);
  }
}

template <typename T>
void relu_forward(std::size_t n, const T* x, T* y) {
  for (std::size_t i = 0; i < n; ++i) y[i] = std::max(x[i], T(0));
}

template <typename T>
void relu_backward(std::size_t n, const T* y, const T* dy, T* dx) {
  // Both operands loaded unconditionally, so the select vectorises (and dx may alias dy).
  for (std::size_t i = 0; i < n; ++i) {
    const T g = dy[i];
    dx[i] = y[i] > T(0) ? g : T(0);
  }
}

bool dropout_keeps(std::uint64_t seed, std::uint64_t index, double rate) {
  return unit_interval(hash_pair(seed, index)) >= rate;
}

template <typename T>
void dropout_forward(std::size_t n, std::uint64_t seed, std::uint64_t first_index, double rate,
                     const T* x, T* y) {
  const T scale = T(1.0 / (1.0 - rate));
  for (std::size_t i = 0; i < n; ++i)
    y[i] = dropout_keeps(seed, first_index + i, rate) ? x[i] * scale : T(0);
}

template <typename T>
void dropout_backward(std::size_t n, std::uint64_t seed, std::uint64_t first_index, double rate,
                      const T* dy, T* dx) {
  dropout_forward(n, seed, first_index, rate, dy, dx);
}

#define E2E_ELEMENTWISE_INSTANTIATE(T)                                                             \
  template void crop_forward<std::uint8_t, T>(const CropGeometry&, const std::uint8_t*, T*, bool); \
  template void crop_forward<T, T>(const CropGeometry&, const T*, T*, bool);                       \
  template void crop_backward<T>(const CropGeometry&, const T*, T*, bool);                         \
  template void normalise_forward<std::uint8_t, T>(std::size_t, const std::uint8_t*, T*);          \
  template void normalise_forward<T, T>(std::size_t, const T*, T*);                                \
  template void normalise_backward<T>(std::size_t, const T*, T*);                                  \
  template void relu_forward<T>(std::size_t, const T*, T*);                                        \
  template void relu_backward<T>(std::size_t, const T*, const T*, T*);                             \
  template void dropout_forward<T>(std::size_t, std::uint64_t, std::uint64_t, double, const T*,    \
                                   T*);                                                            \
  template void dropout_backward<T>(std::size_t, std::uint64_t, std::uint64_t, double, const T*,   \
                                    T*);
E2E_ELEMENTWISE_INSTANTIATE(float)
E2E_ELEMENTWISE_INSTANTIATE(double)
#undef E2E_ELEMENTWISE_INSTANTIATE

}  // namespace e2e::nn
