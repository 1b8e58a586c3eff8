#pragma once
// Builds each kind of layer from its settings and input dims; throws Error(kFormat) with a
// message naming what does not fit (the model builder adds the spec line).
#include <memory>
#include <string>
#include <vector>

#include "core/nn/layers/layer.hpp"
#include "core/nn/model/parameter_set.hpp"

namespace e2e::nn {

struct CropSettings {
  int top = 0, bottom = 0, left = 0, right = 0;
  bool normalise = false;  // also x / 255 - 0.5: the spec's "crop" then "normalise" in one pass
};
struct ConvSettings {
  int filters = 0, kernel_h = 0, kernel_w = 0, stride_h = 1, stride_w = 1;
  bool relu = false;
};
// A slice of the model's per-step vector inputs appended by concat.
struct FeatureSlice {
  int offset = 0, size = 0;
};

std::unique_ptr<Layer> make_crop_layer(std::string name, const Dims& in, const CropSettings& s);
std::unique_ptr<Layer> make_normalise_layer(std::string name, const Dims& in);
std::unique_ptr<Layer> make_conv_layer(std::string name, const Dims& in, const ConvSettings& s,
                                       ParameterSet& params);
std::unique_ptr<Layer> make_relu_layer(std::string name, const Dims& in);
std::unique_ptr<Layer> make_flatten_layer(std::string name, const Dims& in);
std::unique_ptr<Layer> make_concat_layer(std::string name, const Dims& in,
                                         std::vector<FeatureSlice> slices);
std::unique_ptr<Layer> make_dense_layer(std::string name, const Dims& in, int units, bool relu,
                                        ParameterSet& params);
std::unique_ptr<Layer> make_lstm_layer(std::string name, const Dims& in, int units, int steps,
                                       ParameterSet& params);
// `index` tells dropout layers apart so each draws its own masks.
std::unique_ptr<Layer> make_dropout_layer(std::string name, const Dims& in, double rate, int index);

}  // namespace e2e::nn
