#pragma once
// Feeds a trainer: shuffled batches of a training set's split, with every image decoded from PNG,
// augmented as the index says and converted to RGB on a team of threads, while a background thread
// keeps `prefetch` batches ready ahead of the caller.
//
// A batch of B items (samples, or sequences of S steps) holds images B x S x H x W x 3 uint8 RGB,
// measurements B x S x 3 (speed / 100, speed limit / 100, red light 0/1: the models' inputs as in
// the paper's code), hlc B x S and targets B x 3 (steer, throttle, brake). Epochs follow each
// other; the last batch of an epoch may be short. A missing image is Error(kIo), one that does not
// decode Error(kFormat), each naming the file; it surfaces from next().
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "core/agents/model_inputs.hpp"
#include "core/data/training_set.hpp"

namespace e2e::data {

inline constexpr int kMeasurementsPerStep = agents::kModelMeasurements;
inline constexpr int kTargets = 3;

struct BatchReaderOptions {
  bool train = true;       // the split
  bool sequences = false;  // CNN-LSTM sequences instead of samples
  int batch_size = 32;
  bool shuffle = true;
  std::uint64_t seed = 0;
  int threads = 0;  // decoders; 0: all cores
  int prefetch = 2;
};

struct Batch {
  int count = 0;
  int epoch = 0;
  std::vector<std::uint8_t> images;
  std::vector<float> measurements;
  std::vector<std::int32_t> hlc;
  std::vector<float> targets;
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

 private:
  void produce();
  void fill(Batch& batch, const std::vector<const IndexItem*>& items);

  std::shared_ptr<const TrainingSet> set_;
  BatchReaderOptions options_;
  int steps_ = 1;
  std::vector<const IndexItem*> items_;
  std::mutex mutex_;
  std::condition_variable ready_changed_;
  std::deque<Batch> ready_;
  std::vector<Batch> spare_;
  std::exception_ptr error_;
  bool stopping_ = false;
  std::thread producer_;
};

}  // namespace e2e::data
