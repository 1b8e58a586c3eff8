#pragma once
// One pass of a model over one split of a training set, in the set's order and without dropout:
// the validation loss of every epoch and the offline test loss (the paper's Table 2).
// A model of sequence 1 reads the set's samples, a longer one its sequences.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "core/data/pixel_cache.hpp"
#include "core/data/training_set.hpp"
#include "core/nn/model/model.hpp"
#include "core/train/output_losses.hpp"

namespace e2e::train {

struct SplitPassOptions {
  bool train_split = false;
  int batch_size = 64;
  int reader_threads = 0;
  std::int64_t max_batches = 0;  // 0: the whole split
  // A sequence model on shared frames (BatchReaderOptions::shared_frames): fewer frame passes.
  // With exact_augmentation every augmented window keeps its own augmentation: the plain pass's
  // loss, to rounding, but an augmented window shares no frame (half of a set's windows are
  // augmented copies). Without it the augmented windows of a run of neighbours take the run's
  // first window's augmentation, as in training, and share their frames too: the same windows
  // and targets, a fixed (unshuffled, the same every pass) draw of their augmentations.
  bool shared_frames = false;
  bool exact_augmentation = true;
  std::shared_ptr<const data::PixelCache> pixel_cache;  // the set's decoded images, if any
};

// Items of a split for `model` (samples or sequences).
std::int64_t split_items(const data::TrainingSet& set, const nn::Model& model, bool train_split);
// Batches a pass over `items` takes.
std::int64_t pass_batches(std::int64_t items, int batch_size, std::int64_t max_batches);

// `on_batch(done, total)` is called after each batch; returning false cancels with
// Error(kBadState, "cancelled"). An empty split is Error(kInvalidArg) from the reader.
OutputLosses evaluate_split(nn::Model& model, const std::shared_ptr<const data::TrainingSet>& set,
                            const SplitPassOptions& options,
                            const std::function<bool(std::int64_t, std::int64_t)>& on_batch);

}  // namespace e2e::train
