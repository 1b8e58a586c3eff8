// The portable GEMM tile: plain loops the compiler vectorises for the baseline instruction set.
// It is the fallback on CPUs without AVX2 and the double-precision path of the gradient checks.
#include <algorithm>
#include <cstddef>

#include "core/nn/kernels/gemm_blocking.hpp"
#include "core/nn/kernels/gemm_isa.hpp"

namespace e2e::nn::gemm_detail {
namespace {

// 4 rows by 3 groups of 4 columns: 12 SSE2 accumulators, which GCC keeps in registers (wider
// tiles spill and run several times slower).
struct Portable {
  static constexpr int kLanes = 4;
  static constexpr int kMaxVectors = 3;
  static constexpr int kRows = 4;
  static constexpr int kBlockFloats = 4096;

  template <int MR, int NV, bool ColA, typename T>
  static void tile(const Tile<T>& t) {
    constexpr int W = NV * kLanes;
    const int width = (NV - 1) * kLanes + t.tail;
    T acc[MR][W];
    for (int i = 0; i < MR; ++i)
      for (int j = 0; j < W; ++j) {
        const bool in = j < width;
        acc[i][j] = t.load_c ? (in ? t.c[i * t.ldc + j] : T(0))
                             : (t.bias != nullptr && in ? t.bias[j] : T(0));
      }
    for (int s = 0; s < t.segments; ++s) {
      const T* as = t.a + s * t.a_stride;
      for (int p = 0; p < t.segment_depth; ++p) {
        const T* b = t.b + s * t.b_stride + p * t.ldb;
        for (int i = 0; i < MR; ++i) {
          const T a = ColA ? as[i + p * t.lda] : as[i * t.lda + p];
          for (int j = 0; j < W; ++j) acc[i][j] += a * b[j];
        }
      }
    }
    for (int i = 0; i < MR; ++i)
      for (int j = 0; j < width; ++j) {
        T& c = t.c[i * t.ldc + j];
        c = t.add_to_c ? c + acc[i][j] : (t.relu ? std::max(acc[i][j], T(0)) : acc[i][j]);
      }
  }
};

}  // namespace

void gemm_portable(const GemmArgs<float>& args) {
  run_gemm<Portable>(args);
}
void gemm_portable(const GemmArgs<double>& args) {
  run_gemm<Portable>(args);
}

}  // namespace e2e::nn::gemm_detail
