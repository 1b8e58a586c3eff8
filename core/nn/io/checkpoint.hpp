#pragma once
// Model checkpoints: the spec, every weight with its Adam moments, the seed and the step count,
// in a versioned little-endian format closed by a CRC-32 (docs/NN.md), written atomically.
// Loading checks everything and says which problem a file has: not a checkpoint, another
// version, truncated, corrupt (checksum), or mismatched (tensors that do not fit the spec).
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "core/nn/model/model.hpp"

namespace e2e::nn {

inline constexpr char kCheckpointMagic[9] = "E2EMODEL";
inline constexpr std::uint32_t kCheckpointVersion = 1;

std::string encode_checkpoint(const Model& model);
void save_checkpoint(const Model& model, const std::string& path);

// A model with the checkpoint's spec, weights, optimiser state and seed; `options` gives the
// threads, Adam settings and clipping.
std::unique_ptr<Model> decode_checkpoint(std::string_view bytes, const std::string& source,
                                         const ModelOptions& options);
std::unique_ptr<Model> load_checkpoint(const std::string& path, const ModelOptions& options);

// Restores weights and optimiser state into an existing model with the same spec.
void load_checkpoint_into(Model& model, const std::string& path);

}  // namespace e2e::nn
