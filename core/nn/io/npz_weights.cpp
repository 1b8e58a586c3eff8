#include "core/nn/io/npz_weights.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "core/base/atomic_file.hpp"
#include "core/base/error.hpp"
#include "core/base/file_read.hpp"
#include "core/nn/io/npy_format.hpp"
#include "core/nn/io/zip_store.hpp"

namespace e2e::nn {

std::string encode_npz_weights(const Model& model) {
  const ParameterSet& p = model.parameters();
  std::vector<ZipEntry> entries;
  for (std::size_t id = 0; id < p.infos().size(); ++id) {
    const ParameterInfo& info = p.infos()[id];
    std::vector<float> out(info.size);
    to_export_layout(info, p.value(static_cast<int>(id)), out.data());
    entries.push_back({info.name + ".npy", encode_npy(info.export_shape(), out.data())});
    if (!info.zero_twin.empty()) {
      std::fill(out.begin(), out.end(), 0.0f);
      entries.push_back({info.zero_twin + ".npy", encode_npy(info.export_shape(), out.data())});
    }
  }
  return encode_zip(entries);
}

void export_npz(const Model& model, const std::string& path) {
  write_file_atomic(path, encode_npz_weights(model));
}

void decode_npz_weights(Model& model, std::string_view bytes, const std::string& source) {
  std::map<std::string, NpyArray> arrays;
  for (ZipEntry& e : decode_zip(bytes, source)) {
    if (e.name.size() < 4 || e.name.compare(e.name.size() - 4, 4, ".npy") != 0)
      fail(ErrorCode::kFormat, source + ": entry '" + e.name + "' is not a .npy array");
    const std::string name = e.name.substr(0, e.name.size() - 4);
    arrays[name] = decode_npy(e.data, source + ": " + name);
  }
  ParameterSet& p = model.parameters();
  std::vector<float> values(p.values(), p.values() + p.count());
  auto take = [&](const std::string& name, const std::vector<int>& shape) -> NpyArray {
    auto it = arrays.find(name);
    if (it == arrays.end())
      fail(ErrorCode::kFormat, source + ": mismatched: no '" + name + "' (the model needs " +
                                   shape_string(shape) + ")");
    if (it->second.shape != shape)
      fail(ErrorCode::kFormat, source + ": mismatched: '" + name + "' has shape " +
                                   shape_string(it->second.shape) + ", the model needs " +
                                   shape_string(shape));
    NpyArray a = std::move(it->second);
    arrays.erase(it);
    return a;
  };
  for (const ParameterInfo& info : p.infos()) {
    NpyArray a = take(info.name, info.export_shape());
    if (!info.zero_twin.empty()) {
      // PyTorch's two LSTM biases are always summed; e2edrive keeps their sum.
      const NpyArray twin = take(info.zero_twin, info.export_shape());
      for (std::size_t i = 0; i < a.data.size(); ++i) a.data[i] += twin.data[i];
    }
    for (std::size_t i = 0; i < a.data.size(); ++i)
      if (!std::isfinite(a.data[i]))
        fail(ErrorCode::kFormat,
             source + ": '" + info.name + "' holds a non-finite value at " + std::to_string(i));
    from_export_layout(info, a.data.data(), values.data() + info.offset);
  }
  if (!arrays.empty())
    fail(ErrorCode::kFormat,
         source + ": mismatched: '" + arrays.begin()->first + "' is not a weight of this model");
  std::copy(values.begin(), values.end(), p.values());
  model.optimizer().reset(p.count());
  p.mark_changed();
}

void import_npz(Model& model, const std::string& path) {
  decode_npz_weights(model, read_file(path), path);
}

}  // namespace e2e::nn
