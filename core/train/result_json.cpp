#include "core/train/result_json.hpp"

#include "core/data/json_text.hpp"

namespace e2e::train {

using data::JsonObject;

std::string train_result_json(const TrainResult& r) {
  const std::string time_s = JsonObject()
                                 .add("data", r.data_s)
                                 .add("forward", r.forward_s)
                                 .add("backward", r.backward_s)
                                 .add("optimizer", r.optimizer_s)
                                 .add("validation", r.validation_s)
                                 .str();
  return JsonObject()
      .add("epochs_completed", r.epochs_completed)
      .add("epochs_run", r.epochs_run)
      .add("best_epoch", r.best_epoch)
      .add("best_val_loss", r.best_val_loss)
      .add("stopped_early", r.stopped_early)
      .add("finished", r.finished)
      .add("resumed", r.resumed)
      .add("train_items", r.train_items)
      .add("val_items", r.val_items)
      .add("items_per_s", r.items_per_s)
      .add("elapsed_s", r.elapsed_s)
      .add_raw("time_s", time_s)
      .str();
}

std::string test_loss_result_json(const TestLossResult& r) {
  JsonObject per_output;
  for (std::size_t i = 0; i < r.per_output.size() && i < r.outputs.size(); ++i)
    per_output.add(r.outputs[i], r.per_output[i]);
  return JsonObject()
      .add("loss", r.loss)
      .add_raw("per_output", per_output.str())
      .add("items", r.items)
      .add("split", r.split)
      .str();
}

}  // namespace e2e::train
