#pragma once
// The offline test loss of a trained model (the paper's Table 2): a checkpoint's mean squared
// error, total and per output, over a training set's split: samples for a model of sequence 1,
// sequences for a longer one. Usually the set was prepared from a recording in the test town.
#include <cstdint>
#include <string>
#include <vector>

#include "core/base/progress.hpp"

namespace e2e::train {

struct TestLossOptions {
  std::string split = "all";  // "all", "train" or "val"
  int batch_size = 64;
  int threads = 0;         // the model's kernels; 0: all cores
  int reader_threads = 0;  // image decoders; 0: all cores
};

struct TestLossResult {
  double loss = 0;                   // mean over outputs
  std::vector<double> per_output;    // the MSE of each output
  std::vector<std::string> outputs;  // their names, from the model spec
  std::int64_t items = 0;
  std::string split;
};

// Progress: stage "test_loss", done/total in batches; returning false cancels with
// Error(kBadState, "cancelled"). Errors: the checkpoint's (kIo missing, kFormat corrupt), the
// set's, Error(kInvalidArg) for a bad split or options, an empty split, or a model that does not
// fit the set.
TestLossResult test_loss(const std::string& checkpoint, const std::string& set_dir,
                         const TestLossOptions& options, const ProgressFn& progress = {});

}  // namespace e2e::train
