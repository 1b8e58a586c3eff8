#pragma once
// A model's weights as a NumPy .npz archive in PyTorch's names and layouts (docs/NN.md):
// "conv1.weight" [out, in, kh, kw], "dense1.weight" [out, in], "lstm1.weight_ih" [4 units, in]
// with gates (i, f, g, o), "lstm1.bias_hh" all zeros. np.load(path) gives a state_dict.
#include <string>

#include "core/nn/model/model.hpp"

namespace e2e::nn {

std::string encode_npz_weights(const Model& model);
void export_npz(const Model& model, const std::string& path);
// Every weight the model has must be present with its exact shape (float32 or float64); an
// unknown entry is refused too. Adam's moments are reset. On error the model is unchanged.
void import_npz(Model& model, const std::string& path);
void decode_npz_weights(Model& model, std::string_view bytes, const std::string& source);

}  // namespace e2e::nn
