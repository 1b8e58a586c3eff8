#pragma once
// The cache blocking shared by every GEMM kernel. A kernel supplies register tiles
// (Kernel::tile<MR, NV, ColMajorA>) of up to kRows rows by kMaxVectors vectors of kLanes columns;
// this loops over column blocks, depth blocks sized so a block of B stays in L1, and row tiles.
// Include only from one kernel translation unit, with the kernel type in an anonymous
// namespace, so that each instruction set's instantiation is a distinct symbol.
#include <algorithm>
#include <array>
#include <cstddef>
#include <utility>

#include "core/nn/kernels/gemm.hpp"

namespace e2e::nn::gemm_detail {

template <typename T>
struct Tile {
  const T* a;
  std::ptrdiff_t lda;
  const T* b;
  std::ptrdiff_t ldb;
  T* c;
  std::ptrdiff_t ldc;
  const T* bias;                      // non-null: start from the bias instead of zero
  int segments;                       // the depth: this many segments ...
  int segment_depth;                  // ... of this many values, ...
  std::ptrdiff_t a_stride, b_stride;  // ... each starting this far on in A and B
  int tail;                           // valid lanes in the last vector, 1..kLanes
  bool load_c;                        // start from C (accumulating, or a later depth block)
  bool relu;
  bool add_to_c;  // finish by adding the tile to C row after row (rows of C may overlap)
};

template <typename T>
using TileFn = void (*)(const Tile<T>&);

template <class Kernel, typename T, bool ColMajorA, std::size_t... I>
constexpr std::array<TileFn<T>, sizeof...(I)> tile_table(std::index_sequence<I...>) {
  constexpr int V = Kernel::kMaxVectors;
  return {&Kernel::template tile<static_cast<int>(I) / V + 1, static_cast<int>(I) % V + 1,
                                 ColMajorA>...};
}

template <class Kernel, typename T>
void run_gemm(const GemmArgs<T>& g) {
  constexpr int L = Kernel::kLanes, V = Kernel::kMaxVectors, R = Kernel::kRows;
  using Seq = std::make_index_sequence<static_cast<std::size_t>(R * V)>;
  static constexpr auto row_major = tile_table<Kernel, T, false>(Seq{});
  static constexpr auto col_major = tile_table<Kernel, T, true>(Seq{});
  const auto& table = g.a_col_major ? col_major : row_major;
  if (g.m <= 0 || g.n <= 0) return;

  // A depth in one piece is one segment per depth block.
  const bool segmented = g.segment_depth > 0;
  const int depth = segmented ? g.segment_depth : 1;
  for (int j0 = 0; j0 < g.n; j0 += V * L) {
    const int width = std::min(V * L, g.n - j0);
    const int nv = (width + L - 1) / L;
    // Depth blocks so that a block of B stays in L1, made of whole segments.
    const int kc = std::max(1, Kernel::kBlockFloats / (nv * L) / depth) * depth;
    Tile<T> t{};
    t.lda = g.lda;
    t.ldb = g.ldb;
    t.ldc = g.ldc;
    t.tail = width - (nv - 1) * L;
    int p0 = 0;
    do {
      const int kb = std::min(kc, g.k - p0);
      std::ptrdiff_t a_at, b_at;
      if (segmented) {
        const int s0 = p0 / depth;
        t.segments = kb / depth;
        t.segment_depth = depth;
        t.a_stride = g.a_segment_stride;
        t.b_stride = g.b_segment_stride;
        a_at = s0 * g.a_segment_stride;
        b_at = s0 * g.b_segment_stride;
      } else {
        t.segments = 1;
        t.segment_depth = kb;
        t.a_stride = t.b_stride = 0;
        a_at = g.a_col_major ? static_cast<std::ptrdiff_t>(p0) * g.lda : p0;
        b_at = static_cast<std::ptrdiff_t>(p0) * g.ldb;
      }
      t.add_to_c = g.accumulate_rows_in_order;
      t.load_c = !t.add_to_c && (g.accumulate || p0 > 0);
      t.bias = (!t.load_c && !t.add_to_c && g.bias != nullptr) ? g.bias + j0 : nullptr;
      t.relu = !t.add_to_c && g.relu && p0 + kb >= g.k;
      t.b = g.b + b_at + j0;
      for (int i0 = 0; i0 < g.m; i0 += R) {
        const int mr = std::min(R, g.m - i0);
        t.a = g.a + a_at + (g.a_col_major ? i0 : static_cast<std::ptrdiff_t>(i0) * g.lda);
        t.c = g.c + static_cast<std::ptrdiff_t>(i0) * g.ldc + j0;
        table[static_cast<std::size_t>((mr - 1) * V + nv - 1)](t);
      }
      p0 += kb;
    } while (p0 < g.k);
  }
}

}  // namespace e2e::nn::gemm_detail
