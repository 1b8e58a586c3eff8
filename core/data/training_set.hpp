#pragma once
// A prepared training set read back: set.json, the sample and sequence index, and the log rows of
// the recording it points at (for every step's measurements and HLC).
#include <memory>
#include <string>
#include <vector>

#include "core/data/recording.hpp"
#include "core/data/training_index.hpp"
#include "core/nn/model/driving_inputs.hpp"

namespace e2e::data {

struct TrainingSet {
  std::string dir, source;
  int width = 0, height = 0;
  // The red-light input's horizon the set was prepared with (model_inputs.hpp); 0 in sets made
  // before it was a choice (a red light anywhere on the route ahead).
  double red_light_horizon_m = 0;
  nn::LightInput light_input = nn::LightInput::kRed;  // set.json "light_input" (absent: red)
  std::vector<EpisodeRecord> episodes;
  std::vector<IndexItem> samples, sequences;
  BadDataReport bad;
};

// Error(kIo) naming SET/set.json when it is missing, kFormat with file and line for a malformed
// index; the recording's own errors as load_recording (images are checked when they are read).
// Mutable for its first owner (test-loss sets the red-light horizon of the model it tests).
std::shared_ptr<TrainingSet> load_training_set(const std::string& set_dir, bool skip_bad = false);

}  // namespace e2e::data
