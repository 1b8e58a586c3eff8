#pragma once
// 2-D convolution with valid padding on HWC images (channels innermost), as patch matrices and
// GEMM: a chunk of output pixels at a time is unrolled into patch rows (im2col) that stay in L2,
// then one GEMM gives the outputs (forward), the weight gradient and the patch gradient, which is
// added back into the input gradient (col2im). Templated on the scalar so the gradient check can
// run the very same code in double.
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

// Output pixels per chunk: patch rows of about 128 KiB, a multiple of the GEMM's row tile.
int conv_chunk_rows(const ConvGeometry& g);
// Scratch of one thread: the patch rows of a chunk and the transposed output gradient of one.
std::size_t conv_scratch_floats(const ConvGeometry& g);

// Weights are kept as w[out_c][patch] (patch in kernel-row, kernel-column, channel order).
// The forward product wants them transposed with padded rows: w_kc[patch][out_c_stride].
template <typename T>
void conv_pack_forward_weights(const ConvGeometry& g, const T* w, T* w_kc);
// The input-gradient product wants w_ck[out_c][patch_stride].
template <typename T>
void conv_pack_backward_weights(const ConvGeometry& g, const T* w, T* w_ck);

// y[pixel][out_c] for the output pixels [p0, p1) of one image, with bias and optional ReLU.
template <typename T>
void conv2d_forward(const ConvGeometry& g, const T* x, const T* w_kc, const T* bias, bool relu,
                    T* y, int p0, int p1, T* scratch);

// One image's share of the gradients: adds to dw[out_c][patch_stride] and db[out_c], and, when
// dx is not null, writes the input gradient. dy must already be masked by the ReLU.
template <typename T>
void conv2d_backward(const ConvGeometry& g, const T* x, const T* w_ck, const T* dy, T* dw, T* db,
                     T* dx, T* scratch);

}  // namespace e2e::nn
