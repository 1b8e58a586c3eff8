#include "core/nn/model/parameter_set.hpp"

#include <numeric>

#include "core/base/error.hpp"

namespace e2e::nn {
namespace {

// Index arithmetic for an axis permutation of up to four axes.
struct Permutation {
  std::vector<int> in_shape, out_shape;
  std::vector<std::size_t> in_strides;  // stride in the internal tensor of each export axis

  explicit Permutation(const ParameterInfo& p) : in_shape(p.shape), out_shape(p.export_shape()) {
    std::vector<std::size_t> strides(in_shape.size(), 1);
    for (int a = static_cast<int>(in_shape.size()) - 2; a >= 0; --a)
      strides[a] = strides[a + 1] * static_cast<std::size_t>(in_shape[a + 1]);
    for (int axis : p.export_axes) in_strides.push_back(strides[axis]);
  }

  // Calls f(export_index, internal_index) for every element.
  template <class F>
  void each(F&& f) const {
    const std::size_t rank = out_shape.size();
    std::vector<int> idx(rank, 0);
    const std::size_t total = std::accumulate(out_shape.begin(), out_shape.end(), std::size_t{1},
                                              [](std::size_t a, int b) { return a * b; });
    for (std::size_t e = 0; e < total; ++e) {
      std::size_t in = 0;
      for (std::size_t a = 0; a < rank; ++a) in += in_strides[a] * static_cast<std::size_t>(idx[a]);
      f(e, in);
      for (int a = static_cast<int>(rank) - 1; a >= 0; --a) {
        if (++idx[a] < out_shape[a]) break;
        idx[a] = 0;
      }
    }
  }
};

}  // namespace

std::vector<int> ParameterInfo::export_shape() const {
  std::vector<int> out;
  for (int axis : export_axes) out.push_back(shape[axis]);
  return out;
}

std::string shape_string(const std::vector<int>& shape) {
  std::string s = "[";
  for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + "]";
}

int ParameterSet::add(ParameterInfo info) {
  if (values_.size() != 0) fail(ErrorCode::kInternal, "parameter added after allocation");
  if (info.export_axes.empty()) {
    info.export_axes.resize(info.shape.size());
    std::iota(info.export_axes.begin(), info.export_axes.end(), 0);
  }
  info.size = 1;
  for (int d : info.shape) info.size *= static_cast<std::size_t>(d);
  info.offset = total_;
  // Each tensor starts on a cache line: the kernels read weights with vector loads.
  total_ += (info.size + 15) / 16 * 16;
  infos_.push_back(std::move(info));
  return static_cast<int>(infos_.size()) - 1;
}

void ParameterSet::allocate() {
  values_.reset(total_);
  grads_.reset(total_);
  mark_changed();
}

int ParameterSet::find(std::string_view name) const {
  for (std::size_t i = 0; i < infos_.size(); ++i)
    if (infos_[i].name == name) return static_cast<int>(i);
  return -1;
}

void to_export_layout(const ParameterInfo& info, const float* internal, float* exported) {
  Permutation(info).each([&](std::size_t e, std::size_t i) { exported[e] = internal[i]; });
}

void from_export_layout(const ParameterInfo& info, const float* exported, float* internal) {
  Permutation(info).each([&](std::size_t e, std::size_t i) { internal[i] = exported[e]; });
}

}  // namespace e2e::nn
