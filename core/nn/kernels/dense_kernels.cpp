#include "core/nn/kernels/dense_kernels.hpp"

#include <algorithm>
#include <cstring>

#include "core/nn/kernels/gemm.hpp"

namespace e2e::nn {

int DenseGeometry::in_stride() const {
  return round_up_to_pad(in);
}
int DenseGeometry::out_stride() const {
  return round_up_to_pad(out);
}

template <typename T>
void dense_pack_weights(const DenseGeometry& g, const T* w, T* w_pad, T* wt_pad) {
  const int os = g.out_stride(), is = g.in_stride();
  for (int i = 0; i < g.in; ++i) {
    std::memcpy(w_pad + static_cast<std::size_t>(i) * os, w + static_cast<std::size_t>(i) * g.out,
                sizeof(T) * g.out);
    for (int o = 0; o < g.out; ++o)
      wt_pad[static_cast<std::size_t>(o) * is + i] = w[static_cast<std::size_t>(i) * g.out + o];
  }
}

template <typename T>
void dense_forward(const DenseGeometry& g, int rows, const T* x, const T* w_pad, const T* bias,
                   bool relu, T* y) {
  GemmArgs<T> mm;
  mm.m = rows, mm.n = g.out, mm.k = g.in;
  mm.a = x, mm.lda = g.in;
  mm.b = w_pad, mm.ldb = g.out_stride();
  mm.c = y, mm.ldc = g.out;
  mm.bias = bias, mm.relu = relu;
  gemm(mm);
}

template <typename T>
void dense_backward(const DenseGeometry& g, int rows, const T* x, const T* wt_pad, const T* dy,
                    T* dy_pad, T* dw, T* db, T* dx) {
  const int os = g.out_stride();
  std::fill(db, db + g.out, T(0));
  for (int r = 0; r < rows; ++r) {
    const T* src = dy + static_cast<std::size_t>(r) * g.out;
    std::memcpy(dy_pad + static_cast<std::size_t>(r) * os, src, sizeof(T) * g.out);
    for (int o = 0; o < g.out; ++o) db[o] += src[o];
  }
  // dw[i][o] = sum_r x[r][i] dy[r][o]: x read column-major as A.
  GemmArgs<T> wg;
  wg.m = g.in, wg.n = g.out, wg.k = rows;
  wg.a = x, wg.lda = g.in, wg.a_col_major = true;
  wg.b = dy_pad, wg.ldb = os;
  wg.c = dw, wg.ldc = g.out;
  gemm(wg);
  if (dx == nullptr) return;
  GemmArgs<T> xg;
  xg.m = rows, xg.n = g.in, xg.k = g.out;
  xg.a = dy, xg.lda = g.out;
  xg.b = wt_pad, xg.ldb = g.in_stride();
  xg.c = dx, xg.ldc = g.in;
  gemm(xg);
}

#define E2E_DENSE_INSTANTIATE(T)                                                                   \
  template void dense_pack_weights<T>(const DenseGeometry&, const T*, T*, T*);                     \
  template void dense_forward<T>(const DenseGeometry&, int, const T*, const T*, const T*, bool,    \
                                 T*);                                                              \
  template void dense_backward<T>(const DenseGeometry&, int, const T*, const T*, const T*, T*, T*, \
                                  T*, T*);
E2E_DENSE_INSTANTIATE(float)
E2E_DENSE_INSTANTIATE(double)
#undef E2E_DENSE_INSTANTIATE

}  // namespace e2e::nn
