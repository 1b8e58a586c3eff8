#pragma once
// A bump allocator for one model's activations, gradients and kernel scratch. The model lays its
// buffers out twice: once measuring (no memory) and once for real into a single zeroed block, so
// a training step at a batch size seen before allocates nothing.
#include <cstddef>
#include <cstdint>

#include "core/nn/tensor/aligned_buffer.hpp"

namespace e2e::nn {

class Arena {
 public:
  // Starts a measuring pass: take() hands out null pointers and only counts.
  void begin_measure();
  // Starts the real pass with room for `bytes` (reallocating only when that grows).
  void begin_allocate(std::size_t bytes);

  // `count` floats on a 64-byte boundary (null while measuring).
  float* take_floats(std::size_t count) { return static_cast<float*>(take(count * sizeof(float))); }
  std::uint8_t* take_bytes(std::size_t count) { return static_cast<std::uint8_t*>(take(count)); }

  std::size_t used() const noexcept { return used_; }
  std::size_t capacity() const noexcept { return block_.size(); }

 private:
  void* take(std::size_t bytes);

  AlignedBuffer<std::byte> block_;
  std::size_t used_ = 0;
  bool measuring_ = true;
};

}  // namespace e2e::nn
