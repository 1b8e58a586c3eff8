#pragma once
// LSTM over sequences, with backpropagation through every time step. Gates follow PyTorch's
// order (input, forget, cell, output) and equations; there is one bias per gate (PyTorch's
// bias_ih + bias_hh). Rows of x are sample-major: row n * steps + t.
#include <cstddef>

namespace e2e::nn {

struct LstmGeometry {
  int batch = 0, steps = 0, in = 0, units = 0;
  int gates() const { return 4 * units; }
  int gate_stride() const;  // padded row of the gate buffers
  int in_stride() const;    // padded row of the transposed input weights
  int rows() const { return batch * steps; }
};

// What the forward pass keeps for the backward one, rows x gate_stride and rows x units.
template <typename T>
struct LstmTrace {
  T* gates;   // activated gates i, f, g, o
  T* cells;   // c_t
  T* hidden;  // h_t
};

// Weights: w_ih[in][4 units], w_hh[units][4 units], bias[4 units].
template <typename T>
void lstm_pack_weights(const LstmGeometry& g, const T* w_ih, T* w_ih_pad, T* w_iht_pad);

// y[batch][units] is the hidden state after the last step.
template <typename T>
void lstm_forward(const LstmGeometry& g, const T* x, const T* w_ih_pad, const T* w_hh,
                  const T* bias, const LstmTrace<T>& trace, T* y);

// Writes dw_ih, dw_hh, db and (unless null) dx. dz is rows x gate_stride scratch (its padding
// columns must hold zeros); dh and dc are batch x units scratch.
template <typename T>
void lstm_backward(const LstmGeometry& g, const T* x, const T* w_iht_pad, const T* w_hh,
                   const LstmTrace<T>& trace, const T* dy, T* dz, T* dh, T* dc, T* dw_ih, T* dw_hh,
                   T* db, T* dx);

}  // namespace e2e::nn
