#pragma once
// The layers without weights: crop, normalise, ReLU, dropout. Each works on `rows` rows of one
// layout and has a backward that gives the input gradient. Crop and normalise read the camera's
// uint8 pixels directly, so the image is never copied to float first.
#include <cstddef>
#include <cstdint>

namespace e2e::nn {

struct CropGeometry {
  int in_h = 0, in_w = 0, channels = 0;
  int top = 0, bottom = 0, left = 0, right = 0;
  int out_h() const { return in_h - top - bottom; }
  int out_w() const { return in_w - left - right; }
  std::size_t in_size() const { return static_cast<std::size_t>(in_h) * in_w * channels; }
  std::size_t out_size() const { return static_cast<std::size_t>(out_h()) * out_w() * channels; }
};

// One image; with `normalise` the kept pixels also go through x / 255 - 0.5 (crop followed by
// normalise, in one pass over the camera bytes).
template <typename In, typename T>
void crop_forward(const CropGeometry& g, const In* x, T* y, bool normalise = false);
// dx (one image) gets dy inside the kept window (divided by 255 with `normalise`), zero elsewhere.
template <typename T>
void crop_backward(const CropGeometry& g, const T* dy, T* dx, bool normalise = false);

// y = x / 255 - 0.5: camera bytes to [-0.5, 0.5].
template <typename In, typename T>
void normalise_forward(std::size_t n, const In* x, T* y);
template <typename T>
void normalise_backward(std::size_t n, const T* dy, T* dx);

template <typename T>
void relu_forward(std::size_t n, const T* x, T* y);
// dx = dy where the ReLU's output y is positive, else 0 (dx may be dy).
template <typename T>
void relu_backward(std::size_t n, const T* y, const T* dy, T* dx);

// Inverted dropout: each element is kept with probability 1 - rate and scaled by 1 / (1 - rate).
// The mask is a hash of (seed, index), so it does not depend on the thread count and the
// backward pass recomputes it instead of storing it.
bool dropout_keeps(std::uint64_t seed, std::uint64_t index, double rate);
template <typename T>
void dropout_forward(std::size_t n, std::uint64_t seed, std::uint64_t first_index, double rate,
                     const T* x, T* y);
template <typename T>
void dropout_backward(std::size_t n, std::uint64_t seed, std::uint64_t first_index, double rate,
                      const T* dy, T* dx);

}  // namespace e2e::nn
