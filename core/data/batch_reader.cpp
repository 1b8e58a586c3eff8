#include "core/data/batch_reader.hpp"

#include <omp.h>

#include <cstring>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/agents/model_inputs.hpp"
#include "core/base/error.hpp"
#include "core/data/augmentation.hpp"
#include "core/data/recording_layout.hpp"
#include "core/map/seeded_random.hpp"

namespace e2e::data {
namespace {

// Messages of skipped items kept for people (the count has them all).
constexpr std::size_t kMaxSkippedProblems = 20;

}  // namespace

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
  bad_.assign(items_.size(), 0);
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

std::vector<std::string> BatchReader::skipped_problems() const {
  std::lock_guard lock(mutex_);
  return skipped_problems_;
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
      // The next batch_size items not known to be bad (the shuffle stays that of all items, so
      // skipping does not change which batch a good item lands in within its epoch's order).
      std::vector<std::size_t> chosen;
      while (pos < order.size() && chosen.size() < static_cast<std::size_t>(options_.batch_size)) {
        if (!bad_[order[pos]]) chosen.push_back(order[pos]);
        ++pos;
      }
      if (chosen.empty()) continue;  // the rest of the epoch was known to be bad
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
      if (batch.count == 0) {  // every item drawn was bad: nothing to hand out
        spare_.push_back(std::move(batch));
        continue;
      }
      ready_.push_back(std::move(batch));
      ready_changed_.notify_all();
    }
  } catch (...) {
    std::lock_guard lock(mutex_);
    error_ = std::current_exception();
    ready_changed_.notify_all();
  }
}

void BatchReader::fill(Batch& batch, const std::vector<std::size_t>& chosen) {
  const std::size_t n = chosen.size(), steps = static_cast<std::size_t>(steps_);
  const std::size_t bytes = image_bytes();
  batch.count = static_cast<int>(n);
  batch.skipped = 0;
  batch.images.resize(n * steps * bytes);
  batch.measurements.resize(n * steps * kMeasurementsPerStep);
  batch.hlc.resize(n * steps);
  batch.targets.resize(n * kTargets);
  std::vector<std::string> errors(n * steps);
  std::vector<char> missing(n * steps, 0);  // not vector<bool>: threads write neighbours
  const int threads = options_.threads > 0 ? options_.threads : omp_get_max_threads();
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::size_t k = 0; k < n * steps; ++k) {
    const IndexItem& it = *items_[chosen[k / steps]];
    const EpisodeRecord& ep = set_->episodes[static_cast<std::size_t>(it.episode)];
    const LogRow& row = ep.rows[it.rows[k % steps]];
    const std::string path =
        ep.dir + "/" +
        image_file(row.frame, ep.meta.cameras[static_cast<std::size_t>(it.camera)].name);
    float* m = batch.measurements.data() + k * kMeasurementsPerStep;
    agents::model_measurements(
        row.speed_kmh, row.speed_limit_kmh,
        agents::red_light_input(row.traffic_light == agents::kRecordedRedLight,
                                row.light_distance_m, set_->red_light_horizon_m),
        m);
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
  if (!options_.skip_bad)
    for (std::size_t k = 0; k < n * steps; ++k)
      if (!errors[k].empty()) fail(missing[k] ? ErrorCode::kIo : ErrorCode::kFormat, errors[k]);

  // Good items move down over the bad ones, in order.
  std::size_t kept = 0;
  const std::size_t per_item_m = steps * kMeasurementsPerStep;
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t bad_step = steps;
    for (std::size_t s = 0; s < steps && bad_step == steps; ++s)
      if (!errors[i * steps + s].empty()) bad_step = s;
    if (bad_step < steps) {
      const std::size_t k = i * steps + bad_step;
      bad_[chosen[i]] = 1;
      const std::int64_t skipped = skipped_items_.fetch_add(1) + 1;
      {
        std::lock_guard lock(mutex_);
        if (skipped_problems_.size() < kMaxSkippedProblems) skipped_problems_.push_back(errors[k]);
      }
      if (skipped == static_cast<std::int64_t>(items_.size()))
        fail(missing[k] ? ErrorCode::kIo : ErrorCode::kFormat,
             set_->dir + ": every item of the split has a bad image (the last: " + errors[k] + ")");
      continue;
    }
    if (kept != i) {
      std::memcpy(batch.images.data() + kept * steps * bytes,
                  batch.images.data() + i * steps * bytes, steps * bytes);
      std::memcpy(batch.measurements.data() + kept * per_item_m,
                  batch.measurements.data() + i * per_item_m, per_item_m * sizeof(float));
      std::memcpy(batch.hlc.data() + kept * steps, batch.hlc.data() + i * steps,
                  steps * sizeof(std::int32_t));
    }
    const IndexItem& it = *items_[chosen[i]];
    batch.targets[kept * kTargets + 0] = it.steer;
    batch.targets[kept * kTargets + 1] = it.throttle;
    batch.targets[kept * kTargets + 2] = it.brake;
    ++kept;
  }
  batch.count = static_cast<int>(kept);
  batch.skipped = static_cast<int>(n - kept);
  batch.images.resize(kept * steps * bytes);
  batch.measurements.resize(kept * per_item_m);
  batch.hlc.resize(kept * steps);
  batch.targets.resize(kept * kTargets);
}

}  // namespace e2e::data
