#pragma once
// Fully connected layer y = x W + b on row batches. W is kept as w[in][out] (the GEMM's natural
// B); the kernels read padded copies made by the pack functions when the weights change.
#include <cstddef>

namespace e2e::nn {

struct DenseGeometry {
  int in = 0, out = 0;
  int in_stride() const;   // padded row of the transposed weights
  int out_stride() const;  // padded row of the weights and of the output gradient
};

template <typename T>
void dense_pack_weights(const DenseGeometry& g, const T* w, T* w_pad, T* wt_pad);

// y[rows][out] = x[rows][in] w + bias, then ReLU when asked.
template <typename T>
void dense_forward(const DenseGeometry& g, int rows, const T* x, const T* w_pad, const T* bias,
                   bool relu, T* y);

// Writes dw[in][out] and db[out]; dx[rows][in] too unless null. dy must already be masked by
// the ReLU; dy_pad is scratch of rows x out_stride.
template <typename T>
void dense_backward(const DenseGeometry& g, int rows, const T* x, const T* wt_pad, const T* dy,
                    T* dy_pad, T* dw, T* db, T* dx);

}  // namespace e2e::nn
