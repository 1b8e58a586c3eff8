#include "core/train/test_loss.hpp"

#include <chrono>

#include "core/base/error.hpp"
#include "core/data/training_set.hpp"
#include "core/nn/io/checkpoint.hpp"
#include "core/train/model_batch.hpp"
#include "core/train/split_pass.hpp"

namespace e2e::train {

TestLossResult test_loss(const std::string& checkpoint, const std::string& set_dir,
                         const TestLossOptions& options, const ProgressFn& progress) {
  const std::string& split = options.split;
  require(split == "all" || split == "train" || split == "val",
          "test loss: split must be all, train or val, got '" + split + "'");
  require(options.batch_size >= 1 && options.batch_size <= 65536,
          "test loss: batch size must be 1..65536, got " + std::to_string(options.batch_size));
  require(options.threads >= 0 && options.reader_threads >= 0,
          "test loss: thread counts must be 0 (all cores) or more");
  nn::ModelOptions mo;
  mo.threads = options.threads;
  const std::unique_ptr<nn::Model> model = nn::load_checkpoint(checkpoint, mo);
  // The red-light input as the model was trained on it (and as the model driver gives it),
  // whatever horizon the test set was prepared with.
  const std::shared_ptr<data::TrainingSet> loaded = data::load_training_set(set_dir);
  loaded->red_light_horizon_m = model->spec().red_light_horizon_m;
  loaded->light_input = model->spec().light_input;
  const std::shared_ptr<const data::TrainingSet> set = loaded;
  const std::string kind = model->spec().sequence > 1 ? "sequences" : "samples";

  // The splits to pass over; "all" leaves out an empty one.
  std::vector<bool> splits;
  for (bool train : {true, false}) {
    if (split != "all" && train != (split == "train")) continue;
    if (split == "all" && split_items(*set, *model, train) == 0) continue;
    splits.push_back(train);
  }
  require(!splits.empty(), set_dir + ": the set has no " + kind);
  std::int64_t total = 0;
  for (bool train : splits)
    total += pass_batches(split_items(*set, *model, train), options.batch_size, 0);

  const auto start = std::chrono::steady_clock::now();
  OutputLosses losses(model->outputs());
  std::int64_t done_before = 0;
  for (bool train : splits) {
    SplitPassOptions po;
    po.train_split = train;
    po.batch_size = options.batch_size;
    po.reader_threads = options.reader_threads;
    losses.merge(evaluate_split(*model, set, po, [&](std::int64_t done, std::int64_t) {
      if (!progress) return true;
      Progress p;
      p.stage = "test_loss";
      p.done = static_cast<std::uint64_t>(done_before + done);
      p.total = static_cast<std::uint64_t>(total);
      p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      p.message = std::string(train ? "train" : "val") + " split";
      return progress(p);
    }));
    done_before += pass_batches(split_items(*set, *model, train), options.batch_size, 0);
  }
  TestLossResult r;
  r.loss = losses.total();
  r.per_output = losses.per_output();
  r.outputs = output_names(*model);
  r.items = losses.items();
  r.split = split;
  return r;
}

}  // namespace e2e::train
