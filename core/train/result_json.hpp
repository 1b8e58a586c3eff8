#pragma once
// Training's and test_loss's results as JSON: the C ABI's last result of e2e_train_run and
// e2e_test_loss_run, and the dicts the Python package returns (docs/TRAIN.md has the keys).
#include <string>

#include "core/train/test_loss.hpp"
#include "core/train/trainer.hpp"

namespace e2e::train {

// epochs_completed, epochs_run, best_epoch, best_val_loss, stopped_early, finished, resumed,
// train_items, val_items, items_per_s, elapsed_s, time_s {data, forward, backward, optimizer,
// validation}.
std::string train_result_json(const TrainResult& r);
// loss, per_output {name: mse}, items, split.
std::string test_loss_result_json(const TestLossResult& r);

}  // namespace e2e::train
