#pragma once
// Inputs for model tests: deterministic images, measurements and one-hot commands.
#include <cstdint>
#include <vector>

#include "core/nn/model/model.hpp"
#include "core/nn/tensor/random.hpp"

namespace e2e::nn::testing {

struct Inputs {
  int samples = 0;
  std::vector<std::uint8_t> images;
  std::vector<float> features;
  BatchView view() const {
    return BatchView{samples, images.data(), images.size(), features.data(), features.size()};
  }
};

// Images of random bytes; features of [0, 1) measurements and a one-hot command per step.
inline Inputs make_inputs(const Model& m, int samples, std::uint64_t seed) {
  Random rng(seed);
  Inputs in;
  in.samples = samples;
  in.images.resize(samples * m.image_bytes_per_sample());
  for (auto& b : in.images) b = static_cast<std::uint8_t>(rng.next() & 0xFF);
  in.features.resize(samples * m.features_per_sample());
  const int per_step = m.spec().features_per_step();
  for (std::size_t at = 0; at < in.features.size(); at += per_step) {
    for (int k = 0; k < 3; ++k) in.features[at + k] = static_cast<float>(rng.uniform(0, 1));
    const int command = static_cast<int>(rng.next() % 4);
    for (int k = 0; k < 4; ++k) in.features[at + 3 + k] = k == command ? 1.0f : 0.0f;
  }
  return in;
}

inline std::vector<float> values_of(const Model& m) {
  return std::vector<float>(m.parameters().values(),
                            m.parameters().values() + m.parameters().count());
}

}  // namespace e2e::nn::testing
