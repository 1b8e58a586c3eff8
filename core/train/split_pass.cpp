#include "core/train/split_pass.hpp"

#include <algorithm>
#include <vector>

#include "core/base/error.hpp"
#include "core/data/batch_reader.hpp"
#include "core/train/model_batch.hpp"

namespace e2e::train {

std::int64_t split_items(const data::TrainingSet& set, const nn::Model& model, bool train_split) {
  const auto& items = model.spec().sequence > 1 ? set.sequences : set.samples;
  return std::count_if(items.begin(), items.end(),
                       [&](const data::IndexItem& it) { return it.train == train_split; });
}

std::int64_t pass_batches(std::int64_t items, int batch_size, std::int64_t max_batches) {
  const std::int64_t all = (items + batch_size - 1) / batch_size;
  return max_batches > 0 ? std::min(all, max_batches) : all;
}

OutputLosses evaluate_split(nn::Model& model, const std::shared_ptr<const data::TrainingSet>& set,
                            const SplitPassOptions& options,
                            const std::function<bool(std::int64_t, std::int64_t)>& on_batch) {
  data::BatchReaderOptions ro;
  ro.train = options.train_split;
  ro.sequences = model.spec().sequence > 1;
  ro.batch_size = options.batch_size;
  ro.shuffle = false;
  ro.threads = options.reader_threads;
  ro.shared_frames = options.shared_frames && ro.sequences;
  ro.exact_augmentation = options.exact_augmentation;
  ro.pixel_cache = options.pixel_cache;
  check_model_fits(model, *set);
  data::BatchReader reader(set, ro);
  const std::int64_t total = pass_batches(reader.items(), options.batch_size, options.max_batches);
  OutputLosses losses(model.outputs());
  data::Batch batch;
  std::vector<float> features;
  for (std::int64_t b = 0; b < total; ++b) {
    reader.next(batch);
    if (batch.frames > 0)
      model.evaluate_loss(model_shared_batch(batch, features), batch.targets.data(),
                          batch.targets.size());
    else
      model.evaluate_loss(model_batch(batch, reader.steps(), features), batch.targets.data(),
                          batch.targets.size());
    losses.add(model.last_outputs(), batch.targets.data(), batch.count);
    if (on_batch && !on_batch(b + 1, total)) fail(ErrorCode::kBadState, "cancelled");
  }
  return losses;
}

}  // namespace e2e::train
