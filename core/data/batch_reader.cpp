#include "core/data/batch_reader.hpp"

#include <omp.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <tuple>

#include "core/base/error.hpp"
#include "core/base/first_exception.hpp"
#include "core/base/seeded_random.hpp"
#include "core/data/augmentation.hpp"
#include "core/data/pixel_cache.hpp"
#include "core/data/recording_layout.hpp"
#include "core/nn/model/driving_inputs.hpp"

namespace e2e::data {
namespace {

// Messages of skipped items kept for people (the count has them all).
constexpr std::size_t kMaxSkippedProblems = 20;

}  // namespace

// One step of a batch: the row's model measurements and HLC, and the camera image decoded,
// augmented and converted to RGB into `rgb`. Returns "" or the problem (naming the file), with
// `missing` set for an image that is not there.
std::string BatchReader::read_step(const EpisodeRecord& ep, const LogRow& row, int camera,
                                   int augment, std::uint64_t augment_seed, std::uint8_t* rgb,
                                   float* measurements, std::int32_t& hlc, char& missing) const {
  nn::model_measurements(row.speed_kmh, row.speed_limit_kmh,
                         nn::red_light_input(nn::light_marked(row.traffic_light, set_->light_input),
                                             row.light_distance_m, set_->red_light_horizon_m),
                         measurements);
  hlc = row.hlc;
  if (options_.pixel_cache) {
    const auto episode = static_cast<int>(&ep - set_->episodes.data());
    const auto at = static_cast<std::size_t>(&row - ep.rows.data());
    if (const std::uint8_t* p = options_.pixel_cache->frame(episode, camera, at)) {
      // As after a decode: the stored BGR bytes, augmented (on a copy) and converted.
      cv::Mat cached(set_->height, set_->width, CV_8UC3, const_cast<std::uint8_t*>(p));
      cv::Mat out(set_->height, set_->width, CV_8UC3, rgb);
      const Augmentation kind = augmentation_from_id(augment);
      if (kind == Augmentation::kNone) {
        cv::cvtColor(cached, out, cv::COLOR_BGR2RGB);
      } else {
        // One buffer per decoding thread, reused: no allocation per augmented frame.
        thread_local cv::Mat bgr;
        cached.copyTo(bgr);
        apply_augmentation(bgr, kind, augment_seed);
        cv::cvtColor(bgr, out, cv::COLOR_BGR2RGB);
      }
      return {};
    }
  }
  const std::string path =
      ep.dir + "/" + image_file(row.frame, ep.meta.cameras[static_cast<std::size_t>(camera)].name);
  try {
    cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
    if (bgr.empty()) {
      missing = std::filesystem::exists(path) ? 0 : 1;
      return path +
             (missing ? ": missing image" : ": cannot decode the PNG (truncated or corrupt)");
    }
    if (bgr.cols != set_->width || bgr.rows != set_->height)
      return path + ": image is " + std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) +
             ", expected " + std::to_string(set_->width) + "x" + std::to_string(set_->height);
    apply_augmentation(bgr, augmentation_from_id(augment), augment_seed);
    cv::Mat out(set_->height, set_->width, CV_8UC3, rgb);
    cv::cvtColor(bgr, out, cv::COLOR_BGR2RGB);
    return {};
  } catch (const std::exception& e) {
    return path + ": " + e.what();
  }
}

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
  if (options_.shared_frames) {
    require(options_.sequences, "dataset: shared frames are for sequences");
    require(!options_.skip_bad, "dataset: shared frames do not go with skip_bad");
    require(options_.run_length >= 1 && options_.run_length <= 1024,
            "dataset: run length must be 1..1024");
    // The interval between a window's last two steps, as most windows have it.
    std::map<std::int64_t, std::int64_t> gaps;
    for (const IndexItem* it : items_)
      if (it->rows.size() >= 2 && it->rows[it->rows.size() - 2] > 0)
        ++gaps[static_cast<std::int64_t>(it->rows.back() - it->rows[it->rows.size() - 2])];
    std::int64_t most = 0;
    for (const auto& [gap, n] : gaps)
      if (n > most && gap > 0) most = n, run_gap_ = gap;
    group_windows();
  }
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

// Runs of one episode, camera and kind (plain or augmented) whose targets are a multiple of the
// interval apart, in target order: the same every epoch, so sorted once.
void BatchReader::group_windows() {
  struct Key {
    int episode, camera, augmented;
    std::int64_t residue, row;
    std::size_t item;
    bool operator<(const Key& o) const {
      return std::tie(episode, camera, augmented, residue, row, item) <
             std::tie(o.episode, o.camera, o.augmented, o.residue, o.row, o.item);
    }
  };
  std::vector<Key> keys;
  keys.reserve(items_.size());
  for (std::size_t i = 0; i < items_.size(); ++i) {
    const IndexItem& it = *items_[i];
    const auto row = static_cast<std::int64_t>(it.rows.back());
    keys.push_back({it.episode, it.camera, it.augment != 0, row % run_gap_, row, i});
  }
  std::sort(keys.begin(), keys.end());
  grouped_.clear();
  group_ends_.clear();
  for (std::size_t k = 0; k < keys.size(); ++k) {
    grouped_.push_back(keys[k].item);
    const bool last = k + 1 == keys.size() || keys[k + 1].episode != keys[k].episode ||
                      keys[k + 1].camera != keys[k].camera ||
                      keys[k + 1].augmented != keys[k].augmented ||
                      keys[k + 1].residue != keys[k].residue ||
                      (options_.exact_augmentation && keys[k].augmented);
    if (last) group_ends_.push_back(k + 1);
  }
}

void BatchReader::shared_order(int epoch, std::vector<std::size_t>& order,
                               std::vector<std::size_t>& aug) {
  SeededRandom r(options_.seed ^ (0x5851F42D4C957F2Dull * static_cast<std::uint64_t>(epoch + 1)));
  const std::size_t run = static_cast<std::size_t>(options_.run_length);
  std::vector<std::pair<std::size_t, std::size_t>> runs;  // [begin, end) into grouped_
  std::size_t g = 0;
  for (const std::size_t end : group_ends_) {
    // The group in runs, the first of a random length so that runs differ from epoch to epoch.
    std::size_t at = g, first = options_.shuffle ? 1 + r.index(run) : run;
    while (at < end) {
      const std::size_t stop = std::min(end, at + first);
      runs.emplace_back(at, stop);
      at = stop;
      first = run;
    }
    g = end;
  }
  if (options_.shuffle)
    for (std::size_t i = runs.size(); i > 1; --i) std::swap(runs[i - 1], runs[r.index(i)]);
  order.clear();
  aug.clear();
  for (const auto& [begin, end] : runs)
    for (std::size_t k = begin; k < end; ++k) {
      order.push_back(grouped_[k]);
      aug.push_back(grouped_[begin]);
    }
}

void BatchReader::produce() {
  std::vector<std::size_t> order(items_.size());
  std::vector<std::size_t> aug;  // shared frames: the item whose augmentation each one takes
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
        if (options_.shared_frames) {
          shared_order(epoch, order, aug);
        } else if (options_.shuffle) {
          SeededRandom r(options_.seed ^
                         (0xA24BAED4963EE407ull * static_cast<std::uint64_t>(epoch + 1)));
          for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[r.index(i)]);
        }
      }
      // The next batch_size items not known to be bad (the shuffle stays that of all items, so
      // skipping does not change which batch a good item lands in within its epoch's order).
      std::vector<std::size_t> chosen, chosen_aug;
      while (pos < order.size() && chosen.size() < static_cast<std::size_t>(options_.batch_size)) {
        if (!bad_[order[pos]]) {
          chosen.push_back(order[pos]);
          if (options_.shared_frames) chosen_aug.push_back(aug[pos]);
        }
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
      if (options_.shared_frames)
        fill_shared(batch, chosen, chosen_aug);
      else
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

// Every distinct (episode, camera, row, augmentation) of the chosen windows once, decoded on the
// team; the windows' steps point at them.
void BatchReader::fill_shared(Batch& batch, const std::vector<std::size_t>& chosen,
                              const std::vector<std::size_t>& aug) {
  struct Frame {
    const EpisodeRecord* ep;
    const LogRow* row;
    int camera, augment;
    std::uint64_t seed;
  };
  const std::size_t n = chosen.size(), steps = static_cast<std::size_t>(steps_);
  std::map<std::tuple<int, int, std::size_t, int, std::uint64_t>, std::int32_t> index;
  std::vector<Frame> frames;
  batch.frame_of.resize(n * steps);
  batch.targets.resize(n * kTargets);
  for (std::size_t i = 0; i < n; ++i) {
    const IndexItem& it = *items_[chosen[i]];
    const IndexItem& look = *items_[aug[i]];
    const EpisodeRecord& ep = set_->episodes[static_cast<std::size_t>(it.episode)];
    for (std::size_t s = 0; s < steps; ++s) {
      const auto key =
          std::make_tuple(it.episode, it.camera, it.rows[s], look.augment, look.augment_seed);
      auto [at, fresh] = index.emplace(key, static_cast<std::int32_t>(frames.size()));
      if (fresh)
        frames.push_back({&ep, &ep.rows[it.rows[s]], it.camera, look.augment, look.augment_seed});
      batch.frame_of[i * steps + s] = at->second;
    }
    batch.targets[i * kTargets + 0] = it.steer;
    batch.targets[i * kTargets + 1] = it.throttle;
    batch.targets[i * kTargets + 2] = it.brake;
  }
  const std::size_t f = frames.size(), bytes = image_bytes();
  batch.count = static_cast<int>(n);
  batch.skipped = 0;
  batch.frames = static_cast<int>(f);
  batch.images.resize(f * bytes);
  batch.measurements.resize(f * kMeasurementsPerStep);
  batch.hlc.resize(f);
  std::vector<std::string> errors(f);
  std::vector<char> missing(f, 0);
  const int threads = options_.threads > 0 ? options_.threads : omp_get_max_threads();
  FirstException thrown;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::size_t k = 0; k < f; ++k) {
    thrown.run([&] {
      const Frame& fr = frames[k];
      errors[k] = read_step(
          *fr.ep, *fr.row, fr.camera, fr.augment, fr.seed, batch.images.data() + k * bytes,
          batch.measurements.data() + k * kMeasurementsPerStep, batch.hlc[k], missing[k]);
    });
  }
  thrown.rethrow();
  for (std::size_t k = 0; k < f; ++k)
    if (!errors[k].empty()) fail(missing[k] ? ErrorCode::kIo : ErrorCode::kFormat, errors[k]);
}

void BatchReader::fill(Batch& batch, const std::vector<std::size_t>& chosen) {
  const std::size_t n = chosen.size(), steps = static_cast<std::size_t>(steps_);
  const std::size_t bytes = image_bytes();
  batch.count = static_cast<int>(n);
  batch.skipped = 0;
  batch.frames = 0;
  batch.frame_of.clear();
  batch.images.resize(n * steps * bytes);
  batch.measurements.resize(n * steps * kMeasurementsPerStep);
  batch.hlc.resize(n * steps);
  batch.targets.resize(n * kTargets);
  std::vector<std::string> errors(n * steps);
  std::vector<char> missing(n * steps, 0);  // not vector<bool>: threads write neighbours
  const int threads = options_.threads > 0 ? options_.threads : omp_get_max_threads();
  FirstException thrown;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::size_t k = 0; k < n * steps; ++k) {
    thrown.run([&] {
      const IndexItem& it = *items_[chosen[k / steps]];
      const EpisodeRecord& ep = set_->episodes[static_cast<std::size_t>(it.episode)];
      errors[k] =
          read_step(ep, ep.rows[it.rows[k % steps]], it.camera, it.augment, it.augment_seed,
                    batch.images.data() + k * bytes,
                    batch.measurements.data() + k * kMeasurementsPerStep, batch.hlc[k], missing[k]);
    });
  }
  thrown.rethrow();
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
