#pragma once
// Feeds a trainer: shuffled batches of a training set's split, with every image decoded from PNG,
// augmented as the index says and converted to RGB on a team of threads, while a background thread
// keeps `prefetch` batches ready ahead of the caller.
//
// A batch of B items (samples, or sequences of S steps) holds images B x S x H x W x 3 uint8 RGB,
// measurements B x S x 3 (speed / 100, speed limit / 100, red light 0/1: the models' inputs as in
// the paper's code), hlc B x S and targets B x 3 (steer, throttle, brake). Epochs follow each
// other; the last batch of an epoch may be short. A missing image is Error(kIo), one that does not
// decode (or has the wrong size) Error(kFormat), each naming the file; it surfaces from next().
// With skip_bad such an item (a sample, or a sequence with one bad step) is left out instead: the
// batch it was drawn into comes out shorter (Batch::skipped says by how many), the reader counts
// it once (skipped_items()) and leaves it out of later epochs without reading it again. Only when
// every item of the split has turned out bad does next() raise the last error.
//
// Shared frames (sequences only, not with skip_bad): an epoch is drawn as runs of neighbouring
// windows (run_length windows of one episode and camera, their targets a sequence interval
// apart, so that they overlap in all but one frame), the runs in a shuffled order; all windows
// of a run take the augmentation of its first. A batch then holds each distinct frame once:
// images F x H x W x 3, measurements F x 3 and hlc F of its F frames, and frame_of B x S, the
// frame of every step; a trainer runs each frame through the convolutional layers once.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/data/training_set.hpp"
#include "core/nn/model/driving_inputs.hpp"

namespace e2e::data {

class PixelCache;

inline constexpr int kMeasurementsPerStep = nn::kModelMeasurements;
inline constexpr int kTargets = 3;

struct BatchReaderOptions {
  bool train = true;       // the split
  bool sequences = false;  // CNN-LSTM sequences instead of samples
  int batch_size = 32;
  bool shuffle = true;
  std::uint64_t seed = 0;
  int threads = 0;  // decoders; 0: all cores
  int prefetch = 2;
  bool skip_bad = false;       // leave items with a missing or undecodable image out (see above)
  bool shared_frames = false;  // see above
  int run_length = 8;          // windows per run with shared frames
  // Shared frames: an augmented window shares its frames with no other, so every window keeps
  // its own augmentation and a pass gives exactly the plain pass's inputs (validation).
  bool exact_augmentation = false;
  // The set's decoded images (pixel_cache.hpp): frames it holds are copied from it instead of
  // decoded; the batches are the same bytes either way.
  std::shared_ptr<const PixelCache> pixel_cache;
};

struct Batch {
  int count = 0;
  int epoch = 0;
  // Items drawn into this batch and left out as bad (skip_bad). A draw in which every item was
  // bad is not handed out at all; skipped_items() counts those too.
  int skipped = 0;
  std::vector<std::uint8_t> images;
  std::vector<float> measurements;
  std::vector<std::int32_t> hlc;
  std::vector<float> targets;
  // Shared frames: the batch's distinct frames, and each step's frame (count x steps); empty
  // otherwise (then images and inputs are per step).
  int frames = 0;
  std::vector<std::int32_t> frame_of;
};

class BatchReader {
 public:
  // Error(kInvalidArg) for an empty split or bad options.
  BatchReader(std::shared_ptr<const TrainingSet> set, const BatchReaderOptions& options);
  ~BatchReader();
  BatchReader(const BatchReader&) = delete;
  BatchReader& operator=(const BatchReader&) = delete;

  std::int64_t items() const { return static_cast<std::int64_t>(items_.size()); }
  int steps() const { return steps_; }
  int height() const { return set_->height; }
  int width() const { return set_->width; }
  int batch_size() const { return options_.batch_size; }
  std::size_t image_bytes() const { return static_cast<std::size_t>(height()) * width() * 3; }

  // Takes the next batch (its buffers are swapped into `out`, whose old ones are reused).
  void next(Batch& out);

  // Items left out as bad so far (skip_bad), each counted once, and the first messages.
  std::int64_t skipped_items() const { return skipped_items_.load(); }
  std::vector<std::string> skipped_problems() const;

 private:
  void produce();
  // Decodes the items (indices into items_) into the batch; with skip_bad, bad ones are marked
  // in bad_ and compacted away.
  void fill(Batch& batch, const std::vector<std::size_t>& chosen);
  // Shared frames: this epoch's order of items (runs of neighbouring windows, shuffled), and for
  // each the item whose augmentation it takes (its run's first).
  void shared_order(int epoch, std::vector<std::size_t>& order, std::vector<std::size_t>& aug);
  std::string read_step(const EpisodeRecord& ep, const LogRow& row, int camera, int augment,
                        std::uint64_t augment_seed, std::uint8_t* rgb, float* measurements,
                        std::int32_t& hlc, char& missing) const;
  void fill_shared(Batch& batch, const std::vector<std::size_t>& chosen,
                   const std::vector<std::size_t>& aug);
  void group_windows();
  std::int64_t run_gap_ = 1;  // rows between the targets of overlapping windows
  // Shared frames: the items sorted into groups of overlapping windows, and each group's end.
  std::vector<std::size_t> grouped_, group_ends_;

  std::shared_ptr<const TrainingSet> set_;
  BatchReaderOptions options_;
  int steps_ = 1;
  std::vector<const IndexItem*> items_;
  std::vector<char> bad_;  // per item, written by the producer thread only
  std::atomic<std::int64_t> skipped_items_{0};
  std::vector<std::string> skipped_problems_;  // guarded by mutex_
  mutable std::mutex mutex_;
  std::condition_variable ready_changed_;
  std::deque<Batch> ready_;
  std::vector<Batch> spare_;
  std::exception_ptr error_;
  bool stopping_ = false;
  std::thread producer_;
};

}  // namespace e2e::data
