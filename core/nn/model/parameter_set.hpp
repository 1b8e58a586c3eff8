#pragma once
// All trainable tensors of a model in one flat, aligned block (and their gradients in another),
// so the optimiser, clipping and checkpoints work on plain arrays. Each tensor keeps its internal
// layout and how it maps onto the PyTorch layout used by the .npz export (docs/NN.md).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/nn/tensor/aligned_buffer.hpp"

namespace e2e::nn {

enum class InitKind {
  kZeros,
  kGlorotUniform,  // U(-l, l), l = sqrt(6 / (fan_in + fan_out)), Keras's default kernel init
  kOrthogonal,     // rows of the [units][4 units] recurrent kernel orthonormal (Keras's default)
  kLstmBias,       // zeros with the forget gate's slice at 1 (Keras's unit_forget_bias)
};

struct ParameterInfo {
  std::string name;              // "conv1.weight", as in a PyTorch state_dict
  std::vector<int> shape;        // internal layout, outermost first
  std::vector<int> export_axes;  // export axis i is internal axis export_axes[i]
  std::string zero_twin;         // exported beside this one as zeros (PyTorch's bias_hh), or ""
  InitKind init = InitKind::kZeros;
  double fan_in = 0, fan_out = 0;
  std::size_t offset = 0;  // into the flat block
  std::size_t size = 0;

  std::vector<int> export_shape() const;
};

std::string shape_string(const std::vector<int>& shape);

class ParameterSet {
 public:
  // Declares a tensor; only before allocate(). Returns its id.
  int add(ParameterInfo info);
  // Reserves (zeroed) values and gradients for everything declared.
  void allocate();

  std::size_t count() const noexcept { return total_; }
  const std::vector<ParameterInfo>& infos() const noexcept { return infos_; }
  // The id of a tensor by name, or -1.
  int find(std::string_view name) const;

  float* values() noexcept { return values_.data(); }
  const float* values() const noexcept { return values_.data(); }
  float* grads() noexcept { return grads_.data(); }
  const float* grads() const noexcept { return grads_.data(); }
  float* value(int id) noexcept { return values_.data() + infos_[id].offset; }
  const float* value(int id) const noexcept { return values_.data() + infos_[id].offset; }
  float* grad(int id) noexcept { return grads_.data() + infos_[id].offset; }
  const float* grad(int id) const noexcept { return grads_.data() + infos_[id].offset; }

  // Bumped whenever the values change, so layers know to repack their weight copies.
  std::uint64_t version() const noexcept { return version_; }
  void mark_changed() noexcept { ++version_; }

 private:
  std::vector<ParameterInfo> infos_;
  AlignedBuffer<float> values_, grads_;
  std::size_t total_ = 0;
  std::uint64_t version_ = 1;
};

// Fills every tensor from its InitKind with a stream derived from (seed, name): the same seed
// gives the same weights whatever the order of the layers around a tensor.
void initialize_parameters(ParameterSet& params, std::uint64_t seed);

// Copies between the internal layout and the export (PyTorch) layout of one tensor.
void to_export_layout(const ParameterInfo& info, const float* internal, float* exported);
void from_export_layout(const ParameterInfo& info, const float* exported, float* internal);

}  // namespace e2e::nn
