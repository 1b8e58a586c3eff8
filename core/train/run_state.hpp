#pragma once
// RUN/train.json: what a run is (its identity: the settings that decide its result) and how far
// it got. It is written after every other file of an epoch, so it is the commit point: a resumed
// run trusts it and drops whatever a kill left beyond it.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace e2e::train {

struct RunState {
  // Setting name -> its value as text (set_index, model, batch, seed, learning_rate, ...).
  std::map<std::string, std::string> identity;
  std::string set_dir;  // where the set was at the last call (for people; not identity)
  std::string model_name;
  std::vector<std::string> outputs;
  int epochs = 0;       // planned
  int epochs_done = 0;  // completed and committed
  int best_epoch = 0;   // 0: none yet
  double best_val_loss = 0;
  bool finished = false, stopped_early = false;
  std::int64_t train_items = 0, val_items = 0;
  int threads = 0;  // the model's threads (results are bit-identical for the same count)
};

std::string encode_run_state(const RunState& state);
// Error(kFormat) naming the source for text that is not a train.json.
RunState parse_run_state(std::string_view text, const std::string& source);

// Empty when equal; else "<setting>: the run has <a>, this call <b>" for the first difference.
std::string identity_difference(const std::map<std::string, std::string>& run,
                                const std::map<std::string, std::string>& call);

}  // namespace e2e::train
