#pragma once
// The one matrix product behind conv, dense and LSTM: C (+)= A * B with optional bias and ReLU.
// float runs the best kernel for this CPU (AVX-512, AVX2 or portable, see cpu_isa.hpp); double
// runs the portable kernel and exists for the gradient checks in double precision.
#include <cstddef>

namespace e2e::nn {

// Every B row must be readable up to round_up(n, kGemmPad) elements: the kernels load whole
// vectors and discard the lanes past n, because a masked load inside the inner loop stops GCC
// from keeping the accumulators in registers.
inline constexpr int kGemmPad = 16;

inline constexpr int round_up_to_pad(int n) {
  return (n + kGemmPad - 1) / kGemmPad * kGemmPad;
}

template <typename T>
struct GemmArgs {
  int m = 0, n = 0, k = 0;
  // A(i, p) = a[i * lda + p], or a[i + p * lda] when a_col_major.
  const T* a = nullptr;
  std::ptrdiff_t lda = 0;
  bool a_col_major = false;
  // The depth may be made of segments of segment_depth values, segment s reading A and B
  // from a + s * a_segment_stride and b + s * b_segment_stride (within a segment A and B are
  // as above). One product then reads the patches of a convolution straight from a
  // channels-last image (a segment per kernel row), or adds up every kernel row of a
  // convolution that lands on one image row. 0: the depth is one piece.
  int segment_depth = 0;
  std::ptrdiff_t a_segment_stride = 0, b_segment_stride = 0;
  // B(p, j) = b[p * ldb + j], rows padded as above.
  const T* b = nullptr;
  std::ptrdiff_t ldb = 0;
  // C(i, j) = c[i * ldc + j]; only the m x n block is written.
  T* c = nullptr;
  std::ptrdiff_t ldc = 0;
  bool accumulate = false;  // C += A B instead of C = A B
  // C += A B with each row of the product added to C in turn, after it is computed, so rows of C
  // may overlap in memory: the input gradient of a convolution is added straight onto the
  // image (col2im inside the GEMM). Not with bias or relu.
  bool accumulate_rows_in_order = false;
  const T* bias = nullptr;  // n values added to every row (not with accumulate)
  bool relu = false;        // C = max(C, 0) on the final result
};

void gemm(const GemmArgs<float>& args);
void gemm(const GemmArgs<double>& args);

}  // namespace e2e::nn
