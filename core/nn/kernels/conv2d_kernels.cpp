#include "core/nn/kernels/conv2d_kernels.hpp"

#include <algorithm>
#include <cstring>

#include "core/nn/kernels/gemm.hpp"

namespace e2e::nn {

int ConvGeometry::patch_stride() const {
  return round_up_to_pad(patch());
}
int ConvGeometry::out_c_stride() const {
  return round_up_to_pad(out_c);
}

std::size_t conv_scratch_floats(const ConvGeometry& g) {
  return static_cast<std::size_t>(g.pixels()) * g.out_c;
}

std::size_t conv_backward_weights_floats(const ConvGeometry& g) {
  return static_cast<std::size_t>(g.out_c) * g.patch_stride() + kGemmPad;
}

template <typename T>
void conv_pack_forward_weights(const ConvGeometry& g, const T* w, T* w_kc) {
  const int k = g.patch(), ld = g.out_c_stride();
  for (int o = 0; o < g.out_c; ++o)
    for (int p = 0; p < k; ++p) w_kc[static_cast<std::size_t>(p) * ld + o] = w[o * k + p];
}

template <typename T>
void conv_pack_backward_weights(const ConvGeometry& g, const T* w, T* w_ck) {
  const int k = g.patch(), ld = g.patch_stride();
  for (int o = 0; o < g.out_c; ++o)
    std::memcpy(w_ck + static_cast<std::size_t>(o) * ld, w + static_cast<std::size_t>(o) * k,
                sizeof(T) * k);
}

template <typename T>
void conv2d_forward(const ConvGeometry& g, const T* x, const T* w_kc, const T* bias, bool relu,
                    T* y, int row0, int row1) {
  // Within one output row, consecutive pixels' patches start stride_w pixels apart and each
  // kernel row of a patch is a contiguous run: A is read from x in place, one segment per
  // kernel row.
  const int ow = g.out_w();
  for (int oy = row0; oy < row1; ++oy) {
    GemmArgs<T> mm;
    mm.m = ow, mm.n = g.out_c, mm.k = g.patch();
    mm.a = x + static_cast<std::size_t>(oy) * g.stride_h * g.in_w * g.in_c;
    mm.lda = static_cast<std::ptrdiff_t>(g.stride_w) * g.in_c;
    mm.segment_depth = g.kernel_w * g.in_c;
    mm.a_segment_stride = static_cast<std::ptrdiff_t>(g.in_w) * g.in_c;
    mm.b_segment_stride = static_cast<std::ptrdiff_t>(mm.segment_depth) * g.out_c_stride();
    mm.b = w_kc, mm.ldb = g.out_c_stride();
    mm.c = y + static_cast<std::size_t>(oy) * ow * g.out_c, mm.ldc = g.out_c;
    mm.bias = bias, mm.relu = relu;
    gemm(mm);
  }
}

template <typename T>
void conv2d_backward(const ConvGeometry& g, const T* x, const T* y, T* dy, T* dw, T* db, T* dx,
                     const T* w_ck, T* scratch) {
  const int oc = g.out_c, ow = g.out_w(), oh = g.out_h(), pixels = g.pixels();
  const int run = g.kernel_w * g.in_c;
  const std::ptrdiff_t ks = g.patch_stride();
  const std::ptrdiff_t in_row = static_cast<std::ptrdiff_t>(g.in_w) * g.in_c;
  const std::ptrdiff_t pixel_step = static_cast<std::ptrdiff_t>(g.stride_w) * g.in_c;
  T* dy_t = scratch;  // dy transposed, [oc][pixels], for the input gradient
  // The weight gradient takes the output rows in groups of about 128 pixels (one row where rows
  // are longer): the deeper layers' rows are 5 to 34 pixels long, and a product per row loaded
  // and stored dw's block every few pixels of depth (docs/BENCHMARKS.md, session 11). Grouping
  // conv2's 72-pixel rows made it slower: its input row no longer stays in L1 across the
  // product's column blocks.
  const int group = std::max(1, 128 / ow);
  for (int oy0 = 0; oy0 < oh; oy0 += group) {
    const int rows = std::min(group, oh - oy0);
    for (int oy = oy0; oy < oy0 + rows; ++oy) {
      T* row = dy + static_cast<std::size_t>(oy) * ow * oc;
      const T* y_row = y != nullptr ? y + static_cast<std::size_t>(oy) * ow * oc : nullptr;
      // The ReLU's mask and the bias gradient, and dy transposed when dx is wanted.
      for (int ox = 0; ox < ow; ++ox)
        for (int o = 0; o < oc; ++o) {
          const std::size_t i = static_cast<std::size_t>(ox) * oc + o;
          const T v = y_row == nullptr || y_row[i] > T(0) ? row[i] : T(0);
          row[i] = v;
          db[o] += v;
        }
      if (dx != nullptr)
        for (int o = 0; o < oc; ++o)
          for (int ox = 0; ox < ow; ++ox)
            dy_t[static_cast<std::size_t>(o) * pixels + oy * ow + ox] = row[ox * oc + o];
    }
    // dw[o][k] += sum_p dy[p][o] * patch[p][k] over the group's pixels, one kernel row at a time:
    // dy read column-major as A (still in L1) and B the input itself, pixel rows stride_w * in_c
    // apart (overlapping, which reading allows), one segment per output row.
    for (int kh = 0; kh < g.kernel_h; ++kh) {
      GemmArgs<T> wg;
      wg.m = oc, wg.n = run, wg.k = rows * ow;
      wg.a = dy + static_cast<std::size_t>(oy0) * ow * oc, wg.lda = oc, wg.a_col_major = true;
      wg.segment_depth = ow;
      wg.a_segment_stride = static_cast<std::ptrdiff_t>(ow) * oc;
      wg.b = x + (oy0 * g.stride_h + kh) * in_row, wg.ldb = pixel_step;
      wg.b_segment_stride = g.stride_h * in_row;
      wg.c = dw + kh * run, wg.ldc = ks;
      wg.accumulate = true;
      gemm(wg);
    }
  }
  if (dx == nullptr) return;
  // dx += dy w one image row at a time: every (output row, kernel row) pair that lands on the
  // row is a segment of one product (output rows oy_hi, oy_hi - 1, ... with kernel rows kh0,
  // kh0 + stride_h, ...), and the product's rows (one per output pixel) are added onto their
  // overlapping places in the row in order: col2im without a patch buffer.
  for (int iy = 0; iy < g.in_h; ++iy) {
    T* dx_row = dx + iy * in_row;
    std::fill(dx_row, dx_row + in_row, T(0));
    const int oy_hi = std::min(oh - 1, iy / g.stride_h);
    const int oy_lo = std::max(0, (iy - g.kernel_h + g.stride_h) / g.stride_h);
    if (oy_hi < oy_lo) continue;
    const int kh0 = iy - oy_hi * g.stride_h;
    GemmArgs<T> xg;
    xg.m = ow, xg.n = run, xg.k = (oy_hi - oy_lo + 1) * oc;
    xg.a = dy_t + oy_hi * ow, xg.lda = pixels, xg.a_col_major = true;
    xg.b = w_ck + kh0 * run, xg.ldb = ks;
    xg.segment_depth = oc;
    xg.a_segment_stride = -ow;
    xg.b_segment_stride = static_cast<std::ptrdiff_t>(g.stride_h) * run;
    xg.c = dx_row, xg.ldc = pixel_step;
    xg.accumulate_rows_in_order = true;
    gemm(xg);
  }
}

#define E2E_CONV_INSTANTIATE(T)                                                                \
  template void conv_pack_forward_weights<T>(const ConvGeometry&, const T*, T*);               \
  template void conv_pack_backward_weights<T>(const ConvGeometry&, const T*, T*);              \
  template void conv2d_forward<T>(const ConvGeometry&, const T*, const T*, const T*, bool, T*, \
                                  int, int);                                                   \
  template void conv2d_backward<T>(const ConvGeometry&, const T*, const T*, T*, T*, T*, T*,    \
                                   const T*, T*);
E2E_CONV_INSTANTIATE(float)
E2E_CONV_INSTANTIATE(double)
#undef E2E_CONV_INSTANTIATE

}  // namespace e2e::nn
