#include "core/train/model_batch.hpp"

#include "core/base/error.hpp"
#include "core/nn/model/driving_inputs.hpp"

namespace e2e::train {

void check_model_fits(const nn::Model& model, const data::TrainingSet& set) {
  const nn::ModelSpec& s = model.spec();
  const std::string& what = set.dir;
  const int set_steps = s.sequence > 1 && !set.sequences.empty()
                            ? static_cast<int>(set.sequences.front().rows.size())
                            : 1;
  const std::string name = "model '" + s.name + "'";
  require(s.image_h == set.height && s.image_w == set.width && s.image_c == 3,
          name + " takes images of " + std::to_string(s.image_h) + "x" + std::to_string(s.image_w) +
              "x" + std::to_string(s.image_c) + ", the images of " + what + " are " +
              std::to_string(set.height) + "x" + std::to_string(set.width) + "x3");
  require(s.features_per_step() == nn::kModelFeatures,
          name + " takes " + std::to_string(s.features_per_step()) +
              " vector inputs per step; training feeds " + std::to_string(nn::kModelFeatures) +
              " (measurements 3: speed, speed limit, red light; hlc 4: a one-hot)");
  require(model.outputs() == data::kTargets,
          name + " has " + std::to_string(model.outputs()) + " outputs; the targets are " +
              std::to_string(data::kTargets) + " (steer, throttle, brake)");
  require(s.sequence == 1 || set.sequences.empty() || s.sequence == set_steps,
          name + " takes sequences of " + std::to_string(s.sequence) + " steps, the sequences of " +
              what + " have " + std::to_string(set_steps) +
              " (prepare the set with --sequence-length " + std::to_string(s.sequence) + ")");
}

std::vector<std::string> output_names(const nn::Model& model) {
  std::vector<std::string> names = model.spec().outputs;
  for (int i = static_cast<int>(names.size()); i < model.outputs(); ++i)
    names.push_back("output" + std::to_string(i));
  return names;
}

namespace {

// The seven inputs of each of the batch's first n steps (or frames).
void fill_features(const data::Batch& batch, std::size_t n, std::vector<float>& features) {
  features.resize(n * nn::kModelFeatures);
  for (std::size_t k = 0; k < n; ++k)
    nn::model_features(batch.measurements.data() + k * data::kMeasurementsPerStep, batch.hlc[k],
                       features.data() + k * nn::kModelFeatures);
}

}  // namespace

nn::BatchView model_batch(const data::Batch& batch, int steps, std::vector<float>& features) {
  fill_features(batch, static_cast<std::size_t>(batch.count) * static_cast<std::size_t>(steps),
                features);
  nn::BatchView v;
  v.samples = batch.count;
  v.images = batch.images.data();
  v.image_bytes = batch.images.size();
  v.features = features.data();
  v.feature_count = features.size();
  return v;
}

nn::SharedBatchView model_shared_batch(const data::Batch& batch, std::vector<float>& features) {
  fill_features(batch, static_cast<std::size_t>(batch.frames), features);
  nn::SharedBatchView v;
  v.samples = batch.count;
  v.frames = batch.frames;
  v.images = batch.images.data();
  v.image_bytes = batch.images.size();
  v.features = features.data();
  v.feature_count = features.size();
  v.frame_of = batch.frame_of.data();
  v.frame_of_count = batch.frame_of.size();
  return v;
}

}  // namespace e2e::train
