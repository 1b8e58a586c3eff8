#pragma once
// The model spec language: one statement per line, '#' starts a comment (docs/NN.md).
//
//   model cnn                     name (optional)
//   image 180x300x3               the camera input: H x W x C bytes (required, once)
//   input measurements 3          a float vector input per time step (any number, in order)
//   sequence 5                    time steps per sample (default 1; more needs an lstm)
//   red_light_horizon 12          the red-light input counts a red light only within this many
//                                 metres of its stop line (as the training set was prepared; the
//                                 model driver gives the same); absent: any light on the route
//   light_input not_green         the input marks yellow lights too (absent: red only, the
//                                 paper's); as the training set was prepared
//   crop top=70                   top= bottom= left= right=
//   normalise                     x / 255 - 0.5
//   conv 24 5x5 stride=2 relu     filters, kernel (KxK or K), stride=S or SHxSW, optional relu
//   relu | flatten | dropout 0.2
//   concat measurements hlc       append vector inputs of the same step
//   dense 100 relu                units, optional relu
//   lstm 10                       units; consumes the sequence, outputs the last hidden state
//   output steer throttle brake   names of the outputs (their count is checked)
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/nn/model/driving_inputs.hpp"

namespace e2e::nn {

enum class LayerKind {
  kCrop,
  kNormalise,
  kConv,
  kRelu,
  kFlatten,
  kConcat,
  kDense,
  kLstm,
  kDropout
};

struct LayerSpec {
  LayerKind kind = LayerKind::kRelu;
  int line = 0;   // in the text it came from, for messages
  int units = 0;  // conv filters, dense and lstm units
  int kernel_h = 0, kernel_w = 0, stride_h = 1, stride_w = 1;
  bool relu = false;
  int top = 0, bottom = 0, left = 0, right = 0;
  double rate = 0;
  std::vector<std::string> inputs;  // concat
  bool operator==(const LayerSpec& o) const;
};

struct VectorInput {
  std::string name;
  int size = 0;
  bool operator==(const VectorInput&) const = default;
};

struct ModelSpec {
  std::string name = "custom";
  int image_h = 0, image_w = 0, image_c = 0;
  std::vector<VectorInput> vectors;
  int sequence = 1;
  double red_light_horizon_m = 0;  // 0: not given (a red light anywhere on the route ahead)
  LightInput light_input = LightInput::kRed;
  std::vector<LayerSpec> layers;
  std::vector<std::string> outputs;
  bool operator==(const ModelSpec&) const = default;

  int features_per_step() const;
};

// Throws Error(kFormat) naming the line and what is wrong. Checks the syntax; whether the layers
// fit together is checked when a Model is built from the spec.
ModelSpec parse_model_spec(std::string_view text);
// The canonical text of a spec; parse_model_spec(format_model_spec(s)) == s up to line numbers.
std::string format_model_spec(const ModelSpec& spec);
// The text of a built-in model ("cnn", "cnn_lstm"), or nullopt.
std::optional<std::string_view> builtin_model_text(std::string_view name);
std::vector<std::string> builtin_model_names();
// A built-in name or a spec text.
ModelSpec resolve_model_spec(std::string_view name_or_text);

}  // namespace e2e::nn
