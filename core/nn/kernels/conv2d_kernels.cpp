#include "core/nn/kernels/conv2d_kernels.hpp"

#include <algorithm>
#include <cstring>

#include "core/nn/kernels/gemm.hpp"

namespace e2e::nn {
namespace {

constexpr int kChunkBytes = 128 * 1024;
constexpr int kRowMultiple = 8;  // the AVX-512 tile height; the other tiles divide it

// Unrolls the patches of output pixels [p0, p1) into rows of `ld` floats.
template <typename T>
void im2col(const ConvGeometry& g, const T* x, int p0, int p1, T* rows, std::ptrdiff_t ld) {
  const int ow = g.out_w();
  const int run = g.kernel_w * g.in_c;
  for (int p = p0; p < p1; ++p) {
    const int oy = p / ow, ox = p % ow;
    T* dst = rows + (p - p0) * ld;
    for (int kh = 0; kh < g.kernel_h; ++kh) {
      const T* src = x + (static_cast<std::size_t>(oy * g.stride_h + kh) * g.in_w +
                          static_cast<std::size_t>(ox) * g.stride_w) *
                             g.in_c;
      std::memcpy(dst + kh * run, src, sizeof(T) * run);
    }
  }
}

// Adds patch-row gradients back onto the image they were unrolled from.
template <typename T>
void col2im_add(const ConvGeometry& g, const T* rows, std::ptrdiff_t ld, int p0, int p1, T* dx) {
  const int ow = g.out_w();
  const int run = g.kernel_w * g.in_c;
  for (int p = p0; p < p1; ++p) {
    const int oy = p / ow, ox = p % ow;
    const T* src = rows + (p - p0) * ld;
    for (int kh = 0; kh < g.kernel_h; ++kh) {
      T* dst = dx + (static_cast<std::size_t>(oy * g.stride_h + kh) * g.in_w +
                     static_cast<std::size_t>(ox) * g.stride_w) *
                        g.in_c;
      const T* s = src + kh * run;
      for (int e = 0; e < run; ++e) dst[e] += s[e];
    }
  }
}

}  // namespace

int ConvGeometry::patch_stride() const {
  return round_up_to_pad(patch());
}
int ConvGeometry::out_c_stride() const {
  return round_up_to_pad(out_c);
}

int conv_chunk_rows(const ConvGeometry& g) {
  const int by_size = kChunkBytes / (g.patch_stride() * static_cast<int>(sizeof(float)));
  const int rows = std::max(kRowMultiple, by_size / kRowMultiple * kRowMultiple);
  return std::min(rows, (g.pixels() + kRowMultiple - 1) / kRowMultiple * kRowMultiple);
}

std::size_t conv_scratch_floats(const ConvGeometry& g) {
  const std::size_t chunk = static_cast<std::size_t>(conv_chunk_rows(g));
  return chunk * g.patch_stride() + chunk * g.out_c;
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
    mm.a_segment = g.kernel_w * g.in_c;
    mm.a_segment_stride = static_cast<std::ptrdiff_t>(g.in_w) * g.in_c;
    mm.b = w_kc, mm.ldb = g.out_c_stride();
    mm.c = y + static_cast<std::size_t>(oy) * ow * g.out_c, mm.ldc = g.out_c;
    mm.bias = bias, mm.relu = relu;
    gemm(mm);
  }
}

template <typename T>
void conv2d_backward(const ConvGeometry& g, const T* x, const T* y, T* dy, T* dw, T* db, T* dx,
                     const T* w_ck, T* scratch) {
  const int chunk = conv_chunk_rows(g), pixels = g.pixels(), oc = g.out_c;
  const std::ptrdiff_t ld = g.patch_stride();
  T* rows = scratch;
  T* dy_t = scratch + static_cast<std::size_t>(chunk) * ld;
  if (dx != nullptr) std::fill(dx, dx + g.in_size(), T(0));
  for (int c0 = 0; c0 < pixels; c0 += chunk) {
    const int c1 = std::min(pixels, c0 + chunk), n = c1 - c0;
    T* dy_chunk = dy + static_cast<std::size_t>(c0) * oc;
    const std::size_t count = static_cast<std::size_t>(n) * oc;
    if (y != nullptr) {
      const T* y_chunk = y + static_cast<std::size_t>(c0) * oc;
      for (std::size_t i = 0; i < count; ++i) {
        const T v = dy_chunk[i];
        dy_chunk[i] = y_chunk[i] > T(0) ? v : T(0);
      }
    }
    for (int p = 0; p < n; ++p)
      for (int o = 0; o < oc; ++o) db[o] += dy_chunk[static_cast<std::size_t>(p) * oc + o];
    im2col(g, x, c0, c1, rows, ld);
    // dw[o][k] += sum_p dy[p][o] * rows[p][k]: A is dy read column-major.
    GemmArgs<T> wg;
    wg.m = oc, wg.n = g.patch(), wg.k = n;
    wg.a = dy_chunk, wg.lda = oc, wg.a_col_major = true;
    wg.b = rows, wg.ldb = ld;
    wg.c = dw, wg.ldc = ld;
    wg.accumulate = true;
    gemm(wg);
    if (dx == nullptr) continue;
    // rows[p][k] = sum_o dy[p][o] * w[o][k], with dy transposed so A is read column-major.
    for (int p = 0; p < n; ++p)
      for (int o = 0; o < oc; ++o)
        dy_t[static_cast<std::size_t>(o) * n + p] = dy_chunk[static_cast<std::size_t>(p) * oc + o];
    GemmArgs<T> xg;
    xg.m = n, xg.n = g.patch(), xg.k = oc;
    xg.a = dy_t, xg.lda = n, xg.a_col_major = true;
    xg.b = w_ck, xg.ldb = ld;
    xg.c = rows, xg.ldc = ld;
    gemm(xg);
    col2im_add(g, rows, ld, c0, c1, dx);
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
