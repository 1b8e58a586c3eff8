#include "core/nn/kernels/lstm_kernels.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/nn/kernels/gemm.hpp"

namespace e2e::nn {
namespace {

template <typename T>
T sigmoid(T v) {
  return T(1) / (T(1) + std::exp(-v));
}

}  // namespace

int LstmGeometry::gate_stride() const {
  return round_up_to_pad(gates());
}
int LstmGeometry::in_stride() const {
  return round_up_to_pad(in);
}

template <typename T>
void lstm_pack_weights(const LstmGeometry& g, const T* w_ih, T* w_ih_pad, T* w_iht_pad) {
  const int gs = g.gate_stride(), is = g.in_stride(), ng = g.gates();
  for (int i = 0; i < g.in; ++i) {
    std::memcpy(w_ih_pad + static_cast<std::size_t>(i) * gs,
                w_ih + static_cast<std::size_t>(i) * ng, sizeof(T) * ng);
    for (int j = 0; j < ng; ++j)
      w_iht_pad[static_cast<std::size_t>(j) * is + i] = w_ih[static_cast<std::size_t>(i) * ng + j];
  }
}

template <typename T>
void lstm_forward(const LstmGeometry& g, const T* x, const T* w_ih_pad, const T* w_hh,
                  const T* bias, const LstmTrace<T>& trace, T* y) {
  const int H = g.units, ng = g.gates(), gs = g.gate_stride();
  // Input projections of every step at once; the recurrence adds h_{t-1} w_hh below.
  GemmArgs<T> mm;
  mm.m = g.rows(), mm.n = ng, mm.k = g.in;
  mm.a = x, mm.lda = g.in;
  mm.b = w_ih_pad, mm.ldb = gs;
  mm.c = trace.gates, mm.ldc = gs;
  mm.bias = bias;
  gemm(mm);
  for (int n = 0; n < g.batch; ++n) {
    for (int t = 0; t < g.steps; ++t) {
      const std::size_t r = static_cast<std::size_t>(n) * g.steps + t;
      T* z = trace.gates + r * gs;
      const T* c_prev = t > 0 ? trace.cells + (r - 1) * H : nullptr;
      if (t > 0) {
        const T* h_prev = trace.hidden + (r - 1) * H;
        for (int v = 0; v < H; ++v)
          for (int j = 0; j < ng; ++j)
            z[j] += h_prev[v] * w_hh[static_cast<std::size_t>(v) * ng + j];
      }
      T* c = trace.cells + r * H;
      T* h = trace.hidden + r * H;
      for (int u = 0; u < H; ++u) {
        const T i = sigmoid(z[u]), f = sigmoid(z[H + u]);
        const T gg = std::tanh(z[2 * H + u]), o = sigmoid(z[3 * H + u]);
        z[u] = i, z[H + u] = f, z[2 * H + u] = gg, z[3 * H + u] = o;
        c[u] = (c_prev != nullptr ? f * c_prev[u] : T(0)) + i * gg;
        h[u] = o * std::tanh(c[u]);
      }
    }
    std::memcpy(y + static_cast<std::size_t>(n) * H,
                trace.hidden + (static_cast<std::size_t>(n) * g.steps + g.steps - 1) * H,
                sizeof(T) * H);
  }
}

template <typename T>
void lstm_backward(const LstmGeometry& g, const T* x, const T* w_iht_pad, const T* w_hh,
                   const LstmTrace<T>& trace, const T* dy, T* dz, T* dh, T* dc, T* dw_ih, T* dw_hh,
                   T* db, T* dx) {
  const int H = g.units, ng = g.gates(), gs = g.gate_stride();
  std::memcpy(dh, dy, sizeof(T) * g.batch * H);
  std::fill(dc, dc + static_cast<std::size_t>(g.batch) * H, T(0));
  std::fill(dw_hh, dw_hh + static_cast<std::size_t>(H) * ng, T(0));
  for (int t = g.steps - 1; t >= 0; --t) {
    for (int n = 0; n < g.batch; ++n) {
      const std::size_t r = static_cast<std::size_t>(n) * g.steps + t;
      const T* a = trace.gates + r * gs;
      const T* c = trace.cells + r * H;
      const T* c_prev = t > 0 ? trace.cells + (r - 1) * H : nullptr;
      T* d = dz + r * gs;
      T* dhn = dh + static_cast<std::size_t>(n) * H;
      T* dcn = dc + static_cast<std::size_t>(n) * H;
      for (int u = 0; u < H; ++u) {
        const T i = a[u], f = a[H + u], gg = a[2 * H + u], o = a[3 * H + u];
        const T tc = std::tanh(c[u]);
        const T dcell = dcn[u] + dhn[u] * o * (T(1) - tc * tc);
        d[u] = dcell * gg * i * (T(1) - i);
        d[H + u] = (c_prev != nullptr ? dcell * c_prev[u] : T(0)) * f * (T(1) - f);
        d[2 * H + u] = dcell * i * (T(1) - gg * gg);
        d[3 * H + u] = dhn[u] * tc * o * (T(1) - o);
        dcn[u] = dcell * f;
      }
      if (t == 0) continue;
      const T* h_prev = trace.hidden + (r - 1) * H;
      for (int v = 0; v < H; ++v) {
        T s = 0;
        T* dwv = dw_hh + static_cast<std::size_t>(v) * ng;
        const T* wv = w_hh + static_cast<std::size_t>(v) * ng;
        for (int j = 0; j < ng; ++j) {
          s += d[j] * wv[j];
          dwv[j] += h_prev[v] * d[j];
        }
        dhn[v] = s;
      }
    }
  }
  std::fill(db, db + ng, T(0));
  for (int r = 0; r < g.rows(); ++r)
    for (int j = 0; j < ng; ++j) db[j] += dz[static_cast<std::size_t>(r) * gs + j];
  GemmArgs<T> wg;
  wg.m = g.in, wg.n = ng, wg.k = g.rows();
  wg.a = x, wg.lda = g.in, wg.a_col_major = true;
  wg.b = dz, wg.ldb = gs;
  wg.c = dw_ih, wg.ldc = ng;
  gemm(wg);
  if (dx == nullptr) return;
  GemmArgs<T> xg;
  xg.m = g.rows(), xg.n = g.in, xg.k = ng;
  xg.a = dz, xg.lda = gs;
  xg.b = w_iht_pad, xg.ldb = g.in_stride();
  xg.c = dx, xg.ldc = g.in;
  gemm(xg);
}

#define E2E_LSTM_INSTANTIATE(T)                                                              \
  template void lstm_pack_weights<T>(const LstmGeometry&, const T*, T*, T*);                 \
  template void lstm_forward<T>(const LstmGeometry&, const T*, const T*, const T*, const T*, \
                                const LstmTrace<T>&, T*);                                    \
  template void lstm_backward<T>(const LstmGeometry&, const T*, const T*, const T*,          \
                                 const LstmTrace<T>&, const T*, T*, T*, T*, T*, T*, T*, T*);
E2E_LSTM_INSTANTIATE(float)
E2E_LSTM_INSTANTIATE(double)
#undef E2E_LSTM_INSTANTIATE

}  // namespace e2e::nn
