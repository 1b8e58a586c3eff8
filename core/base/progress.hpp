#pragma once
// Progress reports for long work (collection, training, evaluation). The callback returns false to
// cancel; the work then stops cleanly at the next report and throws Error(kBadState, "cancelled").
#include <cstdint>
#include <functional>
#include <string>

namespace e2e {

struct Progress {
  std::string stage;       // what is being done, e.g. "train" or "collect"
  std::uint64_t done = 0;  // units finished
  std::uint64_t total = 0; // units planned; 0 when unknown
  double elapsed_s = 0.0;
  std::string message;     // optional detail, e.g. "epoch 3 val_loss 0.0123"
};

using ProgressFn = std::function<bool(const Progress&)>;

}  // namespace e2e
