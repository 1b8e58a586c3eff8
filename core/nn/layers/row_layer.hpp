#pragma once
// A layer whose every output row depends on the same input row alone (crop, normalise, conv,
// ReLU, flatten, concat, dropout). The model runs a chain of them image by image on each thread,
// so an image's activations are still in L2 when the next layer reads them and the chain costs
// one thread barrier instead of one per layer.
#include "core/nn/layers/layer.hpp"
#include "core/nn/layers/parallel_rows.hpp"

namespace e2e::nn {

class RowLayer : public Layer {
 public:
  RowLayer* row_layer() override { return this; }

  // Rows [begin, end) of the batch described by d (pointers to the whole batch), on thread tid.
  virtual void forward_rows(const LayerData& d, int begin, int end, int tid,
                            const RunContext& ctx) = 0;
  virtual void backward_rows(const LayerData& d, int begin, int end, int tid,
                             const RunContext& ctx) = 0;
  // Called on one thread around a batch's forward_rows / backward_rows calls: repacking weights,
  // zeroing and then adding up per-thread gradient partials.
  virtual void begin_forward(const RunContext& /*ctx*/) {}
  virtual void begin_backward(const RunContext& /*ctx*/) {}
  virtual void end_backward(const RunContext& /*ctx*/) {}

  void forward(const LayerData& d, const RunContext& ctx) override {
    begin_forward(ctx);
    parallel_ranges(ctx.threads, d.rows,
                    [&](int tid, int begin, int end) { forward_rows(d, begin, end, tid, ctx); });
  }
  void backward(const LayerData& d, const RunContext& ctx) override {
    begin_backward(ctx);
    parallel_ranges(ctx.threads, d.rows,
                    [&](int tid, int begin, int end) { backward_rows(d, begin, end, tid, ctx); });
    end_backward(ctx);
  }

 protected:
  using Layer::Layer;
};

}  // namespace e2e::nn
