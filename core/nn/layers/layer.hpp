#pragma once
// A layer of a model: forward and backward over a batch of rows. A row is one image (h x w x c,
// channels innermost) or one vector (c values); before an LSTM a row is one time step of one
// sample (row n * steps + t), after it one sample. Layers with weights declare them in the
// model's ParameterSet when built and write their gradients there on every backward pass.
#include <cstddef>
#include <cstdint>
#include <string>

namespace e2e::nn {

struct Dims {
  int h = 1, w = 1, c = 0;
  bool image = false;  // h x w x c; otherwise a flat vector of c values
  std::size_t size() const { return static_cast<std::size_t>(h) * w * c; }
  std::string str() const;
};

struct RunContext {
  int threads = 1;
  bool training = false;
  std::uint64_t seed = 0;  // with step, seeds the dropout masks
  std::uint64_t step = 0;
  // The model's vector inputs, one row of feature_stride floats per pre-LSTM row.
  const float* features = nullptr;
  int feature_stride = 0;
};

struct LayerData {
  const float* x = nullptr;               // input rows
  const std::uint8_t* x_bytes = nullptr;  // or the camera images, for a layer that reads_bytes()
  float* y = nullptr;                     // output rows
  float* dy = nullptr;                    // backward: gradient of y; the layer may overwrite it
  float* dx = nullptr;                    // backward: gradient of x to write, or null if not needed
  int rows = 0;                           // input rows
};

class RowLayer;

class Layer {
 public:
  virtual ~Layer() = default;
  Layer(const Layer&) = delete;
  Layer& operator=(const Layer&) = delete;

  const std::string& name() const noexcept { return name_; }
  const Dims& in_dims() const noexcept { return in_; }
  const Dims& out_dims() const noexcept { return out_; }
  virtual bool has_parameters() const { return false; }
  virtual bool reads_bytes() const { return false; }
  virtual int output_rows(int rows) const { return rows; }
  // Multiply-adds of the forward pass over `rows` input rows (its GEMMs; elementwise work is not
  // counted). The backward pass does as many again for the weight gradient and, when the input's
  // gradient is wanted, once more for it. Profiles turn this into FLOP/s.
  virtual double multiply_adds(int /*rows*/) const { return 0; }
  // Scratch the layer needs for batches of up to max_rows input rows on `threads` threads; the
  // model hands it over (zeroed) with set_scratch() whenever it lays out its memory.
  virtual std::size_t scratch_floats(int /*max_rows*/, int /*threads*/) const { return 0; }
  virtual void set_scratch(float* /*scratch*/, int /*max_rows*/) {}

  virtual void forward(const LayerData& d, const RunContext& ctx) = 0;
  virtual void backward(const LayerData& d, const RunContext& ctx) = 0;
  // This layer as a RowLayer, or null when its rows depend on each other (dense, LSTM).
  virtual RowLayer* row_layer() { return nullptr; }

 protected:
  Layer(std::string name, const Dims& in, const Dims& out)
      : name_(std::move(name)), in_(in), out_(out) {}

 private:
  std::string name_;
  Dims in_, out_;
};

}  // namespace e2e::nn
