// AVX-512 GEMM tiles: 8 rows by up to 3 vectors of 16 floats, 24 accumulators in registers.
// Compiled with -mavx512f -mavx512vl -mavx512bw -mavx512dq -mfma (core/CMakeLists.txt) and only
// called after cpu_supports(Isa::kAvx512).
#include <immintrin.h>

#include <cstddef>
#include <utility>

#include "core/nn/kernels/gemm_blocking.hpp"
#include "core/nn/kernels/gemm_isa.hpp"

namespace e2e::nn::gemm_detail {
namespace {

#define E2E_INLINE __attribute__((always_inline)) inline

// The tile is written with index sequences rather than loops so that every accumulator index is
// a constant from the start: GCC then keeps all of them in registers.
struct Avx512 {
  static constexpr int kLanes = 16;
  static constexpr int kMaxVectors = 3;
  static constexpr int kRows = 8;
  static constexpr int kBlockFloats = 6144;  // 24 KiB of B per depth block: half of L1

  // Vector I of the tile (row I / NV, column block I % NV) in C; the last column block is masked.
  template <int NV, std::size_t I>
  static E2E_INLINE __m512 load_c(const Tile<float>& t, __mmask16 tail) {
    const float* p = t.c + (I / NV) * t.ldc + 16 * (I % NV);
    return I % NV + 1 == NV ? _mm512_maskz_loadu_ps(tail, p) : _mm512_loadu_ps(p);
  }
  template <int NV, std::size_t I>
  static E2E_INLINE void store_c(const Tile<float>& t, __mmask16 tail, __m512 v) {
    float* p = t.c + (I / NV) * t.ldc + 16 * (I % NV);
    if (I % NV + 1 == NV)
      _mm512_mask_storeu_ps(p, tail, v);
    else
      _mm512_storeu_ps(p, v);
  }

  template <int NV, std::size_t... I>
  static E2E_INLINE void start(__m512* acc, const Tile<float>& t, __mmask16 tail,
                               std::index_sequence<I...>) {
    if (t.load_c) {
      ((acc[I] = load_c<NV, I>(t, tail)), ...);
    } else if (t.bias != nullptr) {
      ((acc[I] = (I % NV + 1 == NV) ? _mm512_maskz_loadu_ps(tail, t.bias + 16 * (I % NV))
                                    : _mm512_loadu_ps(t.bias + 16 * (I % NV))),
       ...);
    } else {
      ((acc[I] = _mm512_setzero_ps()), ...);
    }
  }

  template <int NV, bool ColA, std::size_t... I>
  static E2E_INLINE void step(__m512* acc, const __m512* b, const float* a, std::ptrdiff_t lda,
                              std::index_sequence<I...>) {
    if constexpr (ColA) {
      ((acc[I] = _mm512_fmadd_ps(_mm512_set1_ps(a[I / NV]), b[I % NV], acc[I])), ...);
    } else {
      ((acc[I] = _mm512_fmadd_ps(_mm512_set1_ps(a[(I / NV) * lda]), b[I % NV], acc[I])), ...);
    }
  }

  template <std::size_t... V>
  static E2E_INLINE void load_b(__m512* b, const float* src, std::index_sequence<V...>) {
    ((b[V] = _mm512_loadu_ps(src + 16 * V)), ...);
  }

  template <int NV, std::size_t... I>
  static E2E_INLINE void finish(__m512* acc, const Tile<float>& t, __mmask16 tail,
                                std::index_sequence<I...>) {
    if (t.add_to_c) {
      // Left to right: row i is stored before row i + 1 is loaded, so overlapping rows add up.
      (store_c<NV, I>(t, tail, _mm512_add_ps(acc[I], load_c<NV, I>(t, tail))), ...);
      return;
    }
    // The zero-masked form: GCC 12 warns that _mm512_max_ps reads an undefined vector.
    if (t.relu) ((acc[I] = _mm512_maskz_max_ps(0xFFFF, acc[I], _mm512_setzero_ps())), ...);
    (store_c<NV, I>(t, tail, acc[I]), ...);
  }

  template <int MR, int NV, bool ColA>
  static void tile(const Tile<float>& t) {
    using All = std::make_index_sequence<MR * NV>;
    const __mmask16 tail = static_cast<__mmask16>(0xFFFFu >> (16 - t.tail));
    __m512 acc[MR * NV];
    start<NV>(acc, t, tail, All{});
    const std::ptrdiff_t lda = t.lda, ldb = t.ldb;
    const std::ptrdiff_t a_step = ColA ? lda : 1;
    for (int s = 0; s < t.segments; ++s) {
      const float* a = t.a + s * t.a_stride;
      const float* b = t.b + s * t.b_stride;
      for (int p = 0; p < t.segment_depth; ++p, a += a_step, b += ldb) {
        __m512 bv[NV];
        load_b(bv, b, std::make_index_sequence<NV>{});
        step<NV, ColA>(acc, bv, a, lda, All{});
      }
    }
    finish<NV>(acc, t, tail, All{});
  }
};

#undef E2E_INLINE

}  // namespace

void gemm_avx512(const GemmArgs<float>& args) {
  run_gemm<Avx512>(args);
}

}  // namespace e2e::nn::gemm_detail
