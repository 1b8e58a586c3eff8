#include "core/data/batch_reader.hpp"

#include <omp.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/agents/model_inputs.hpp"
#include "core/base/error.hpp"
#include "core/data/augmentation.hpp"
#include "core/data/recording_layout.hpp"
#include "core/map/seeded_random.hpp"

namespace e2e::data {

BatchReader::BatchReader(std::shared_ptr<const TrainingSet> set, const BatchReaderOptions& options)
    : set_(std::move(set)), options_(options) {
  require(options_.batch_size >= 1 && options_.batch_size <= 65536,
          "dataset: batch size must be 1..65536");
  require(options_.prefetch >= 1 && options_.prefetch <= 64, "dataset: prefetch must be 1..64");
  require(options_.threads >= 0, "dataset: threads must not be negative");
  const std::vector<IndexItem>& all = options_.sequences ? set_->sequences : set_->samples;
  for (const IndexItem& it : all)
    if (it.train == options_.train) items_.push_back(&it);
  require(!items_.empty(), set_->dir + ": the " + (options_.train ? "train" : "val") +
                               " split has no " + (options_.sequences ? "sequences" : "samples"));
  steps_ = static_cast<int>(items_.front()->rows.size());
  producer_ = std::thread([this] { produce(); });
}

BatchReader::~BatchReader() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  ready_changed_.notify_all();
  producer_.join();
}

void BatchReader::next(Batch& out) {
  std::unique_lock lock(mutex_);
  ready_changed_.wait(lock, [&] { return !ready_.empty() || error_; });
  if (ready_.empty()) std::rethrow_exception(error_);
  std::swap(out, ready_.front());
  spare_.push_back(std::move(ready_.front()));  // the caller's old buffers, for reuse
  ready_.pop_front();
  lock.unlock();
  ready_changed_.notify_all();
}

void BatchReader::produce() {
  std::vector<std::size_t> order(items_.size());
  std::size_t pos = order.size();
  int epoch = -1;
  try {
    while (true) {
      {
        std::unique_lock lock(mutex_);
        ready_changed_.wait(lock, [&] {
          return stopping_ || ready_.size() < static_cast<std::size_t>(options_.prefetch);
        });
        if (stopping_) return;
      }
      if (pos >= order.size()) {
        ++epoch;
        pos = 0;
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
        if (options_.shuffle) {
          map::SeededRandom r(options_.seed ^
                              (0xA24BAED4963EE407ull * static_cast<std::uint64_t>(epoch + 1)));
          for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[r.index(i)]);
        }
      }
      const std::size_t end =
          std::min(order.size(), pos + static_cast<std::size_t>(options_.batch_size));
      std::vector<const IndexItem*> chosen;
      for (std::size_t i = pos; i < end; ++i) chosen.push_back(items_[order[i]]);
      pos = end;
      Batch batch;
      {
        std::lock_guard lock(mutex_);
        if (!spare_.empty()) {
          batch = std::move(spare_.back());
          spare_.pop_back();
        }
      }
      batch.epoch = epoch;
      fill(batch, chosen);
      std::lock_guard lock(mutex_);
      ready_.push_back(std::move(batch));
      ready_changed_.notify_all();
    }
  } catch (...) {
    std::lock_guard lock(mutex_);
    error_ = std::current_exception();
    ready_changed_.notify_all();
  }
}

void BatchReader::fill(Batch& batch, const std::vector<const IndexItem*>& items) {
  const std::size_t n = items.size(), steps = static_cast<std::size_t>(steps_);
  const std::size_t bytes = image_bytes();
  batch.count = static_cast<int>(n);
  batch.images.resize(n * steps * bytes);
  batch.measurements.resize(n * steps * kMeasurementsPerStep);
  batch.hlc.resize(n * steps);
  batch.targets.resize(n * kTargets);
  std::vector<std::string> errors(n * steps);
  std::vector<char> missing(n * steps, 0);  // not vector<bool>: threads write neighbours
  const int threads = options_.threads > 0 ? options_.threads : omp_get_max_threads();
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::size_t k = 0; k < n * steps; ++k) {
    const IndexItem& it = *items[k / steps];
    const EpisodeRecord& ep = set_->episodes[static_cast<std::size_t>(it.episode)];
    const LogRow& row = ep.rows[it.rows[k % steps]];
    const std::string path =
        ep.dir + "/" +
        image_file(row.frame, ep.meta.cameras[static_cast<std::size_t>(it.camera)].name);
    float* m = batch.measurements.data() + k * kMeasurementsPerStep;
    agents::model_measurements(row.speed_kmh, row.speed_limit_kmh,
                               row.traffic_light == agents::kRecordedRedLight, m);
    batch.hlc[k] = row.hlc;
    try {
      cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
      if (bgr.empty()) {
        missing[k] = std::filesystem::exists(path) ? 0 : 1;
        errors[k] = path + (missing[k] ? ": missing image"
                                       : ": cannot decode the PNG (truncated or corrupt)");
        continue;
      }
      if (bgr.cols != set_->width || bgr.rows != set_->height) {
        errors[k] = path + ": image is " + std::to_string(bgr.cols) + "x" +
                    std::to_string(bgr.rows) + ", expected " + std::to_string(set_->width) + "x" +
                    std::to_string(set_->height);
        continue;
      }
      apply_augmentation(bgr, augmentation_from_id(it.augment), it.augment_seed);
      cv::Mat rgb(set_->height, set_->width, CV_8UC3, batch.images.data() + k * bytes);
      cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    } catch (const std::exception& e) {
      errors[k] = path + ": " + e.what();
    }
  }
  for (std::size_t k = 0; k < n * steps; ++k)
    if (!errors[k].empty()) fail(missing[k] ? ErrorCode::kIo : ErrorCode::kFormat, errors[k]);
  for (std::size_t i = 0; i < n; ++i) {
    batch.targets[i * kTargets + 0] = items[i]->steer;
    batch.targets[i * kTargets + 1] = items[i]->throttle;
    batch.targets[i * kTargets + 2] = items[i]->brake;
  }
}

}  // namespace e2e::data
