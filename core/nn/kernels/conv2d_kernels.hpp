#pragma once
// 2-D convolution with valid padding on HWC images (channels innermost) as GEMMs over patch
// matrices that are never copied: the forward pass reads patches in place (a segmented A, see
// gemm.hpp), the weight gradient reads them one kernel row at a time, and the input gradient is
// added straight onto the image row by row (GemmArgs::accumulate_rows_in_order). Templated on the
// scalar so the gradient check runs the very same code in double.
//
// Images x must be readable kGemmPad values past their end: the GEMM loads whole vectors.
#include <cstddef>

namespace e2e::nn {

struct ConvGeometry {
  int in_h = 0, in_w = 0, in_c = 0;
  int out_c = 0;
  int kernel_h = 0, kernel_w = 0;
  int stride_h = 1, stride_w = 1;

  int out_h() const { return (in_h - kernel_h) / stride_h + 1; }
  int out_w() const { return (in_w - kernel_w) / stride_w + 1; }
  int pixels() const { return out_h() * out_w(); }
  int patch() const { return kernel_h * kernel_w * in_c; }
  // Floats per patch row: padded so every row starts on a vector and the GEMM may read whole
  // vectors past the patch.
  int patch_stride() const;
  int out_c_stride() const;
  std::size_t in_size() const { return static_cast<std::size_t>(in_h) * in_w * in_c; }
  std::size_t out_size() const { return static_cast<std::size_t>(pixels()) * out_c; }
};

// Backward scratch of one thread: the transposed output gradient of one image.
std::size_t conv_scratch_floats(const ConvGeometry& g);
// Size of w_ck: its rows plus the padding the GEMM may read past the last kernel row.
std::size_t conv_backward_weights_floats(const ConvGeometry& g);

// Weights are kept as w[out_c][patch] (patch in kernel-row, kernel-column, channel order).
// The forward product wants them transposed with padded rows: w_kc[patch][out_c_stride].
template <typename T>
void conv_pack_forward_weights(const ConvGeometry& g, const T* w, T* w_kc);
// The input-gradient product wants w_ck[out_c][patch_stride].
template <typename T>
void conv_pack_backward_weights(const ConvGeometry& g, const T* w, T* w_ck);

// y[pixel][out_c] for the output rows [row0, row1) of one image, with bias and optional ReLU.
template <typename T>
void conv2d_forward(const ConvGeometry& g, const T* x, const T* w_kc, const T* bias, bool relu,
                    T* y, int row0, int row1);

// One image's share of the gradients: adds to dw[out_c][patch_stride] and db[out_c], and, when
// dx is not null, writes the input gradient. With a fused ReLU pass its output y: dy is then
// masked in place (y null: no ReLU).
template <typename T>
void conv2d_backward(const ConvGeometry& g, const T* x, const T* y, T* dy, T* dw, T* db, T* dx,
                     const T* w_ck, T* scratch);

}  // namespace e2e::nn
