// AVX2 GEMM tiles: 4 rows by up to 3 vectors of 8 floats; 12 accumulators, 3 B vectors and a
// broadcast fill the 16 registers. Compiled with -mavx2 -mfma (core/CMakeLists.txt) and only
// called after cpu_supports(Isa::kAvx2).
#include <immintrin.h>

#include <cstddef>
#include <utility>

#include "core/nn/kernels/gemm_blocking.hpp"
#include "core/nn/kernels/gemm_isa.hpp"

namespace e2e::nn::gemm_detail {
namespace {

#define E2E_INLINE __attribute__((always_inline)) inline

// Written with index sequences for the same reason as the AVX-512 tile (gemm_avx512.cpp).
struct Avx2 {
  static constexpr int kLanes = 8;
  static constexpr int kMaxVectors = 3;
  static constexpr int kRows = 4;
  static constexpr int kBlockFloats = 6144;

  // Vector I of the tile (row I / NV, column block I % NV) in C; the last column block is masked.
  template <int NV, std::size_t I>
  static E2E_INLINE __m256 load_c(const Tile<float>& t, __m256i tail) {
    const float* p = t.c + (I / NV) * t.ldc + 8 * (I % NV);
    return I % NV + 1 == NV ? _mm256_maskload_ps(p, tail) : _mm256_loadu_ps(p);
  }
  template <int NV, std::size_t I>
  static E2E_INLINE void store_c(const Tile<float>& t, __m256i tail, __m256 v) {
    float* p = t.c + (I / NV) * t.ldc + 8 * (I % NV);
    if (I % NV + 1 == NV)
      _mm256_maskstore_ps(p, tail, v);
    else
      _mm256_storeu_ps(p, v);
  }

  template <int NV, std::size_t... I>
  static E2E_INLINE void start(__m256* acc, const Tile<float>& t, __m256i tail,
                               std::index_sequence<I...>) {
    if (t.load_c) {
      ((acc[I] = load_c<NV, I>(t, tail)), ...);
    } else if (t.bias != nullptr) {
      ((acc[I] = (I % NV + 1 == NV) ? _mm256_maskload_ps(t.bias + 8 * (I % NV), tail)
                                    : _mm256_loadu_ps(t.bias + 8 * (I % NV))),
       ...);
    } else {
      ((acc[I] = _mm256_setzero_ps()), ...);
    }
  }

  template <int NV, bool ColA, std::size_t... I>
  static E2E_INLINE void step(__m256* acc, const __m256* b, const float* a, std::ptrdiff_t lda,
                              std::index_sequence<I...>) {
    if constexpr (ColA) {
      ((acc[I] = _mm256_fmadd_ps(_mm256_broadcast_ss(a + I / NV), b[I % NV], acc[I])), ...);
    } else {
      ((acc[I] = _mm256_fmadd_ps(_mm256_broadcast_ss(a + (I / NV) * lda), b[I % NV], acc[I])), ...);
    }
  }

  template <std::size_t... V>
  static E2E_INLINE void load_b(__m256* b, const float* src, std::index_sequence<V...>) {
    ((b[V] = _mm256_loadu_ps(src + 8 * V)), ...);
  }

  template <int NV, std::size_t... I>
  static E2E_INLINE void finish(__m256* acc, const Tile<float>& t, __m256i tail,
                                std::index_sequence<I...>) {
    if (t.add_to_c) {
      // Left to right: row i is stored before row i + 1 is loaded, so overlapping rows add up.
      (store_c<NV, I>(t, tail, _mm256_add_ps(acc[I], load_c<NV, I>(t, tail))), ...);
      return;
    }
    if (t.relu) ((acc[I] = _mm256_max_ps(acc[I], _mm256_setzero_ps())), ...);
    (store_c<NV, I>(t, tail, acc[I]), ...);
  }

  template <int MR, int NV, bool ColA>
  static void tile(const Tile<float>& t) {
    using All = std::make_index_sequence<MR * NV>;
    const __m256i tail =
        _mm256_cmpgt_epi32(_mm256_set1_epi32(t.tail), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
    __m256 acc[MR * NV];
    start<NV>(acc, t, tail, All{});
    const std::ptrdiff_t lda = t.lda, ldb = t.ldb;
    const std::ptrdiff_t a_step = ColA ? lda : 1;
    for (int s = 0; s < t.segments; ++s) {
      const float* a = t.a + s * t.a_stride;
      const float* b = t.b + s * t.b_stride;
      for (int p = 0; p < t.segment_depth; ++p, a += a_step, b += ldb) {
        __m256 bv[NV];
        load_b(bv, b, std::make_index_sequence<NV>{});
        step<NV, ColA>(acc, bv, a, lda, All{});
      }
    }
    finish<NV>(acc, t, tail, All{});
  }
};

#undef E2E_INLINE

}  // namespace

void gemm_avx2(const GemmArgs<float>& args) {
  run_gemm<Avx2>(args);
}

}  // namespace e2e::nn::gemm_detail
