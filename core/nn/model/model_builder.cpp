// Turns the spec's layer list into layers, checking that each fits its input.
#include <limits>
#include <string>

#include "core/base/error.hpp"
#include "core/nn/layers/layer_factory.hpp"
#include "core/nn/model/model.hpp"

namespace e2e::nn {
namespace {

[[noreturn]] void spec_error(const LayerSpec& l, const std::string& what) {
  fail(ErrorCode::kFormat, "model spec line " + std::to_string(l.line) + ": " + what);
}

std::vector<FeatureSlice> concat_slices(const ModelSpec& s, const LayerSpec& l) {
  std::vector<FeatureSlice> slices;
  for (const std::string& name : l.inputs) {
    int offset = 0;
    bool found = false;
    for (const VectorInput& v : s.vectors) {
      if (v.name == name) {
        slices.push_back({offset, v.size});
        found = true;
        break;
      }
      offset += v.size;
    }
    if (!found) {
      std::string declared;
      for (const VectorInput& v : s.vectors) declared += (declared.empty() ? "" : ", ") + v.name;
      spec_error(l, "concat: no input named '" + name +
                        "' (declared: " + (declared.empty() ? "none" : declared) + ")");
    }
  }
  return slices;
}

}  // namespace

void Model::build_layers() {
  Dims d{spec_.image_h, spec_.image_w, spec_.image_c, true};
  // Sizes are ints in the layers and kernels: an image or a layer output past INT_MAX values (a
  // spec from a hostile checkpoint) would overflow them.
  constexpr std::size_t kMaxValues = std::numeric_limits<int>::max();
  if (d.size() > kMaxValues)
    spec_error(spec_.layers.front(), "the image " + d.str() + " has " + std::to_string(d.size()) +
                                         " values, more than " + std::to_string(kMaxValues));
  int convs = 0, denses = 0, lstms = 0, others = 0;
  for (std::size_t at = 0; at < spec_.layers.size(); ++at) {
    const LayerSpec& l = spec_.layers[at];
    std::unique_ptr<Layer> layer;
    // The feature extractor ends where the vector inputs or the first dense or lstm come in.
    if (features_end_ == 0 &&
        (l.kind == LayerKind::kConcat || l.kind == LayerKind::kDense || l.kind == LayerKind::kLstm))
      features_end_ = layers_.size();
    param_begin_.push_back(params_.count());
    try {
      switch (l.kind) {
        case LayerKind::kCrop: {
          // A normalise right after the crop runs inside it, saving a pass over every image.
          const bool fuse =
              at + 1 < spec_.layers.size() && spec_.layers[at + 1].kind == LayerKind::kNormalise;
          layer = make_crop_layer("crop" + std::to_string(++others), d,
                                  CropSettings{l.top, l.bottom, l.left, l.right, fuse});
          at += fuse ? 1 : 0;
          break;
        }
        case LayerKind::kNormalise:
          layer = make_normalise_layer("normalise" + std::to_string(++others), d);
          break;
        case LayerKind::kConv:
          layer = make_conv_layer(
              "conv" + std::to_string(++convs), d,
              ConvSettings{l.units, l.kernel_h, l.kernel_w, l.stride_h, l.stride_w, l.relu},
              params_);
          break;
        case LayerKind::kRelu:
          layer = make_relu_layer("relu" + std::to_string(++others), d);
          break;
        case LayerKind::kFlatten:
          layer = make_flatten_layer("flatten" + std::to_string(++others), d);
          break;
        case LayerKind::kConcat:
          if (lstms > 0)
            spec_error(l, "concat after the lstm: the vector inputs are per time step");
          layer =
              make_concat_layer("concat" + std::to_string(++others), d, concat_slices(spec_, l));
          break;
        case LayerKind::kDense:
          layer = make_dense_layer("dense" + std::to_string(++denses), d, l.units, l.relu, params_);
          break;
        case LayerKind::kLstm:
          if (lstms > 0) spec_error(l, "a model has at most one lstm");
          layer = make_lstm_layer("lstm" + std::to_string(++lstms), d, l.units, spec_.sequence,
                                  params_);
          break;
        case LayerKind::kDropout:
          ++others;
          layer = make_dropout_layer("dropout" + std::to_string(others), d, l.rate, others);
          break;
      }
    } catch (const Error& e) {
      // Messages from spec_error() above already name the line.
      if (std::string_view(e.what()).rfind("model spec line", 0) == 0) throw;
      spec_error(l, e.what());
    }
    if (layers_.empty() && !layer->reads_bytes())
      spec_error(l, "the first layer must be crop or normalise, which read the camera's bytes");
    d = layer->out_dims();
    if (d.size() > kMaxValues)
      spec_error(l, "the layer gives " + d.str() + ", " + std::to_string(d.size()) +
                        " values per row, more than " + std::to_string(kMaxValues));
    layers_.push_back(std::move(layer));
  }
  head_ = layers_.size();
  for (std::size_t i = 0; i < layers_.size(); ++i)
    if (layers_[i]->output_rows(spec_.sequence) != spec_.sequence) {
      head_ = i;
      break;
    }
  const LayerSpec& last = spec_.layers.back();
  if (spec_.sequence > 1 && lstms == 0)
    spec_error(last, "sequence " + std::to_string(spec_.sequence) +
                         " needs an lstm to turn the time steps into one prediction");
  if (d.image)
    spec_error(last, "the model must end in a flat vector (flatten, dense), not " + d.str());
  // As many as a dense layer may have units (model_spec.cpp): each output has a loss weight.
  constexpr int kMaxOutputs = 1 << 16;
  if (d.c > kMaxOutputs)
    spec_error(last, "the model gives " + std::to_string(d.c) + " outputs, more than " +
                         std::to_string(kMaxOutputs));
  if (!spec_.outputs.empty() && static_cast<int>(spec_.outputs.size()) != d.c)
    spec_error(last, "output names " + std::to_string(spec_.outputs.size()) +
                         " values but the last layer gives " + std::to_string(d.c));
  if (features_end_ == 0) features_end_ = layers_.size();
  plan_gradients();
}

// Which layers pass a gradient back: those after a layer that trains.
void Model::plan_gradients() {
  needs_input_grad_.clear();
  bool trainable_before = false;
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    needs_input_grad_.push_back(trainable_before);
    trainable_before = trainable_before || trains(i);
  }
}

}  // namespace e2e::nn
