// Weight initialisation with Keras's defaults, which the paper's models were trained with.
#include <cmath>
#include <vector>

#include "core/nn/model/parameter_set.hpp"
#include "core/nn/tensor/random.hpp"

namespace e2e::nn {
namespace {

std::uint64_t name_hash(const std::string& name) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a
  for (unsigned char c : name) h = (h ^ c) * 1099511628211ull;
  return h;
}

// A rows x cols matrix (rows <= cols) with orthonormal rows: Gram-Schmidt on Gaussian rows.
void orthogonal_rows(Random& rng, int rows, int cols, float* out) {
  std::vector<double> m(static_cast<std::size_t>(rows) * cols);
  for (auto& v : m) v = rng.normal();
  for (int r = 0; r < rows; ++r) {
    double* row = m.data() + static_cast<std::size_t>(r) * cols;
    for (int q = 0; q < r; ++q) {
      const double* prev = m.data() + static_cast<std::size_t>(q) * cols;
      double d = 0;
      for (int c = 0; c < cols; ++c) d += row[c] * prev[c];
      for (int c = 0; c < cols; ++c) row[c] -= d * prev[c];
    }
    double norm = 0;
    for (int c = 0; c < cols; ++c) norm += row[c] * row[c];
    norm = std::sqrt(norm);
    for (int c = 0; c < cols; ++c) row[c] /= norm;
  }
  for (std::size_t i = 0; i < m.size(); ++i) out[i] = static_cast<float>(m[i]);
}

}  // namespace

void initialize_parameters(ParameterSet& params, std::uint64_t seed) {
  for (std::size_t id = 0; id < params.infos().size(); ++id) {
    const ParameterInfo& p = params.infos()[id];
    float* v = params.value(static_cast<int>(id));
    Random rng(hash_pair(seed, name_hash(p.name)));
    switch (p.init) {
      case InitKind::kZeros:
        for (std::size_t i = 0; i < p.size; ++i) v[i] = 0.0f;
        break;
      case InitKind::kGlorotUniform: {
        const double limit = std::sqrt(6.0 / (p.fan_in + p.fan_out));
        for (std::size_t i = 0; i < p.size; ++i)
          v[i] = static_cast<float>(rng.uniform(-limit, limit));
        break;
      }
      case InitKind::kOrthogonal:
        orthogonal_rows(rng, p.shape[0], p.shape[1], v);
        break;
      case InitKind::kLstmBias: {
        const std::size_t units = p.size / 4;
        for (std::size_t i = 0; i < p.size; ++i) v[i] = (i >= units && i < 2 * units) ? 1.0f : 0.0f;
        break;
      }
    }
  }
  params.mark_changed();
}

}  // namespace e2e::nn
