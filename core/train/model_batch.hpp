#pragma once
// A reader's batch as a model's input: the images in place, and the seven vector inputs of every
// step built by agents::model_features, the same function the model driver uses when it drives.
#include <string>
#include <vector>

#include "core/data/batch_reader.hpp"
#include "core/data/training_set.hpp"
#include "core/nn/model/model.hpp"

namespace e2e::train {

// Error(kInvalidArg) naming the mismatch (image size, vector inputs, outputs, or a sequence
// length other than the set's) when `model` cannot take the set's samples (a model of sequence
// 1) or sequences. Checked before a run writes anything.
void check_model_fits(const nn::Model& model, const data::TrainingSet& set);

// The spec's output names, or output0, output1, ... when it names none.
std::vector<std::string> output_names(const nn::Model& model);

// Fills `features` (resized) and returns the view of `batch` for the model.
nn::BatchView model_batch(const data::Batch& batch, int steps, std::vector<float>& features);
// The same for a batch of shared frames (batch.frames > 0): the features of each frame.
nn::SharedBatchView model_shared_batch(const data::Batch& batch, std::vector<float>& features);

}  // namespace e2e::train
