#include "core/data/prepare.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <numeric>

#include "core/base/atomic_file.hpp"
#include "core/base/error.hpp"
#include "core/base/seeded_random.hpp"
#include "core/data/augmentation.hpp"
#include "core/data/json_text.hpp"
#include "core/data/recording_stats.hpp"
#include "core/data/training_index.hpp"

namespace e2e::data {
namespace {

namespace fs = std::filesystem;

// Salts that keep the decisions of different steps independent.
enum Purpose : std::uint64_t {
  kSplit = 1,
  kStationary = 2,
  kSmallSteer = 3,
  kHlcOrder = 4,
  kAugmentKind = 5,
};

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  SeededRandom r(h ^ (v + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2)));
  return r.next();
}

// A random value fixed by the seed, the purpose and the item's identity.
std::uint64_t item_hash(std::uint64_t seed, Purpose purpose, const IndexItem& it,
                        std::uint64_t copy) {
  std::uint64_t h = mix(seed, purpose);
  h = mix(h, static_cast<std::uint64_t>(it.episode));
  h = mix(h, it.rows.back());
  h = mix(h, static_cast<std::uint64_t>(it.camera));
  h = mix(h, copy);
  return h;
}
double unit(std::uint64_t h) {
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

void validate(const PrepareOptions& o) {
  require(!o.out.empty(), "prepare: out (the training set folder) is empty");
  require(std::isfinite(o.side_steer_shift) && std::abs(o.side_steer_shift) <= 1,
          "prepare: side steer shift must be in -1..1");
  require(o.small_steer >= 0 && o.small_steer <= 1, "prepare: small steer must be in 0..1");
  require(o.small_steer_keep >= 0 && o.small_steer_keep <= 1,
          "prepare: small steer keep must be in 0..1");
  require(o.large_steer >= 0 && o.large_steer <= 1, "prepare: large steer must be in 0..1");
  require(o.large_steer_copies >= 0 && o.large_steer_copies <= 10,
          "prepare: large steer copies must be 0..10");
  require(o.stationary_keep >= 0 && o.stationary_keep <= 1,
          "prepare: stationary keep must be in 0..1");
  require(o.train_share > 0 && o.train_share <= 1, "prepare: train share must be in (0, 1]");
  require(o.sequence_length >= 1 && o.sequence_length <= 64,
          "prepare: sequence length must be 1..64");
  require(o.sequence_interval >= 1 && o.sequence_interval <= 100,
          "prepare: sequence interval must be 1..100");
  require(o.keyframe_copies >= 0 && o.keyframe_copies <= 10,
          "prepare: keyframe copies must be 0..10");
  require(o.brake_copies >= 0 && o.brake_copies <= 10, "prepare: brake copies must be 0..10");
  require(std::isfinite(o.keyframe_change) && o.keyframe_change >= 0 && o.keyframe_change <= 2,
          "prepare: keyframe change must be in 0..2");
  require(std::isfinite(o.red_light_horizon_m) && o.red_light_horizon_m >= 0 &&
              o.red_light_horizon_m <= 1000,
          "prepare: red light horizon must be 0 (the route's light up to 60 m) or 0..1000 m");
}

// Which episodes train: a seeded shuffle, the first train_share of them (at least one of each
// split when there are two or more episodes).
std::vector<bool> split_episodes(std::size_t n, const PrepareOptions& o) {
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  SeededRandom r(mix(o.seed, kSplit));
  for (std::size_t i = n; i > 1; --i) std::swap(order[i - 1], order[r.index(i)]);
  std::size_t train =
      static_cast<std::size_t>(std::llround(o.train_share * static_cast<double>(n)));
  if (n >= 2) train = std::clamp<std::size_t>(train, 1, o.train_share < 1 ? n - 1 : n);
  std::vector<bool> is_train(n, false);
  for (std::size_t k = 0; k < train && k < n; ++k) is_train[order[k]] = true;
  return is_train;
}

int camera_index(const EpisodeMeta& meta, std::string_view name) {
  for (std::size_t c = 0; c < meta.cameras.size(); ++c)
    if (meta.cameras[c].name == name) return static_cast<int>(c);
  return -1;
}

// Step 1-2 (and the windows of step 8): the camera items of every usable target frame, an
// observation's cameras one after another (the balance keeps them together). A window whose
// older steps lie before the episode's first frame repeats that frame, as the model driver does
// after a reset (unless start_windows is off: then windows begin once they are whole).
std::vector<IndexItem> camera_items(const std::vector<EpisodeRecord>& episodes,
                                    const std::vector<bool>& is_train, const PrepareOptions& o,
                                    int length) {
  std::vector<IndexItem> items;
  const std::size_t span = static_cast<std::size_t>((length - 1) * o.sequence_interval);
  for (std::size_t e = 0; e < episodes.size(); ++e) {
    const EpisodeRecord& ep = episodes[e];
    const int centre = camera_index(ep.meta, "center");
    if (centre < 0) fail(ErrorCode::kFormat, ep.dir + "/meta.json: no camera named center");
    std::vector<std::pair<int, double>> cams{{centre, 0.0}};
    if (o.side_cameras) {
      const int left = camera_index(ep.meta, "left"), right = camera_index(ep.meta, "right");
      if (left >= 0) cams.emplace_back(left, o.side_steer_shift);
      if (right >= 0) cams.emplace_back(right, -o.side_steer_shift);
    }
    const std::int64_t stride = ep.meta.frame_stride;
    const std::int64_t frame_step = static_cast<std::int64_t>(o.sequence_interval) * stride;
    for (std::size_t t = o.start_windows ? 0 : span; t < ep.rows.size(); ++t) {
      const LogRow& target = ep.rows[t];
      if (target.noise_active && !o.include_noisy) continue;
      std::vector<std::size_t> rows;
      bool spaced = true;
      for (int k = length - 1; k >= 0; --k) {
        const std::size_t back = static_cast<std::size_t>(k * o.sequence_interval);
        if (back > t) {
          // Before the first frame: that frame, if no row between it and the target was dropped.
          spaced =
              spaced && target.frame - ep.rows[0].frame == static_cast<std::int64_t>(t) * stride;
          rows.push_back(0);
          continue;
        }
        // Rows dropped as bad would put the steps further apart than the interval.
        spaced = spaced && ep.rows[t - back].frame == target.frame - k * frame_step;
        rows.push_back(t - back);
      }
      if (!spaced) continue;
      for (const auto& [camera, shift] : cams) {
        IndexItem it;
        it.train = is_train[e];
        it.episode = static_cast<int>(e);
        it.camera = camera;
        it.rows = rows;
        it.steer = static_cast<float>(std::clamp(target.steer + shift, -1.0, 1.0));
        it.throttle = static_cast<float>(target.throttle);
        it.brake = static_cast<float>(target.brake);
        items.push_back(std::move(it));
      }
    }
  }
  return items;
}

const LogRow& target_row(const std::vector<EpisodeRecord>& episodes, const IndexItem& it) {
  return episodes[static_cast<std::size_t>(it.episode)].rows[it.rows.back()];
}

// A window whose expert label moves by more than keyframe_change from its previous step's (one
// interval back): a change the history alone does not predict.
bool is_keyframe(const std::vector<EpisodeRecord>& episodes, const IndexItem& it,
                 const PrepareOptions& o) {
  if (o.keyframe_copies == 0 || it.rows.size() < 2) return false;
  const LogRow& now = target_row(episodes, it);
  const LogRow& before =
      episodes[static_cast<std::size_t>(it.episode)].rows[it.rows[it.rows.size() - 2]];
  return std::abs(now.steer - before.steer) > o.keyframe_change ||
         std::abs(now.throttle - before.throttle) > o.keyframe_change ||
         std::abs(now.brake - before.brake) > o.keyframe_change;
}

// Step 6: each sample, then its augmented copy.
std::vector<IndexItem> finish_augment(std::vector<IndexItem> kept, const PrepareOptions& o) {
  if (!o.augment) return kept;
  std::vector<IndexItem> out;
  out.reserve(kept.size() * 2);
  for (std::size_t i = 0; i < kept.size(); ++i) {
    out.push_back(kept[i]);
    IndexItem copy = kept[i];
    const std::uint64_t h = item_hash(o.seed, kAugmentKind, copy, i);
    copy.augment = 1 + static_cast<int>(h % (kAugmentationKinds - 1));
    copy.augment_seed = mix(h, i);
    out.push_back(std::move(copy));
  }
  return out;
}

// The observations of camera_items' output: [begin, end) runs of items with the same episode and
// target row (its cameras).
std::vector<std::pair<std::size_t, std::size_t>> observations(const std::vector<IndexItem>& items) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < items.size();) {
    std::size_t j = i + 1;
    while (j < items.size() && items[j].episode == items[i].episode &&
           items[j].rows.back() == items[i].rows.back())
      ++j;
    out.emplace_back(i, j);
    i = j;
  }
  return out;
}

// Steps 3-6. The stationary, steering and HLC decisions are taken per observation, on the
// expert's own (centre) label, so that an observation's side cameras stay with it: balancing on
// the shifted labels would keep the straight road's side copies (|0 +/- shift| > small) and drop
// its centre samples, so that most straight-road samples carried a synthetic correction.
// With per_camera_balance, the decisions of old: per camera sample, on its shifted label.
std::vector<IndexItem> balance_and_augment(std::vector<IndexItem> items,
                                           const std::vector<EpisodeRecord>& episodes,
                                           const PrepareOptions& o,
                                           std::int64_t* keyframes = nullptr,
                                           std::int64_t* braking = nullptr) {
  std::vector<std::pair<std::size_t, std::size_t>> groups;
  if (o.per_camera_balance) {
    for (std::size_t i = 0; i < items.size(); ++i) groups.emplace_back(i, i + 1);
  } else {
    groups = observations(items);
  }
  // The decisions' key: the observation's centre item, or the camera item itself.
  auto key = [&](const std::pair<std::size_t, std::size_t>& g) -> IndexItem {
    IndexItem k = items[g.first];
    if (!o.per_camera_balance) k.camera = -1;
    return k;
  };
  std::vector<std::pair<std::size_t, std::size_t>> kept;
  for (const auto& g : groups) {
    const IndexItem k = key(g);
    const LogRow& row = target_row(episodes, k);
    // A keyframe escapes the downsampling: the change points most worth learning (pulling away
    // at a green light, braking for a red one) are often at a standstill or on a straight road.
    const bool keyframe = is_keyframe(episodes, k, o);
    const bool brakes = o.brake_copies > 0 && row.brake > nn::kPaperBrakeThreshold &&
                        std::abs(row.speed_kmh) >= kStationaryKmh;
    if (!keyframe && std::abs(row.speed_kmh) < kStationaryKmh &&
        unit(item_hash(o.seed, kStationary, k, 0)) >= o.stationary_keep)
      continue;
    const double steer =
        o.per_camera_balance ? std::abs(static_cast<double>(k.steer)) : std::abs(row.steer);
    if (!keyframe && !brakes && steer < o.small_steer &&
        unit(item_hash(o.seed, kSmallSteer, k, 0)) >= o.small_steer_keep)
      continue;
    int copies = steer > o.large_steer ? 1 + o.large_steer_copies : 1;
    if (keyframe) {
      copies += o.keyframe_copies;
      if (keyframes != nullptr) ++*keyframes;
    }
    if (brakes) {
      copies += o.brake_copies;
      if (braking != nullptr) ++*braking;
    }
    for (int c = 0; c < copies; ++c) kept.push_back(g);
  }

  if (o.balance_hlc) {
    std::array<std::vector<std::size_t>, 4> by_hlc;
    for (std::size_t i = 0; i < kept.size(); ++i)
      by_hlc[static_cast<std::size_t>(target_row(episodes, items[kept[i].first]).hlc)].push_back(i);
    std::size_t rarest = SIZE_MAX;
    for (int h = 1; h <= 3; ++h)
      if (!by_hlc[h].empty()) rarest = std::min(rarest, by_hlc[h].size());
    std::vector<bool> drop(kept.size(), false);
    for (int h = 1; h <= 3; ++h) {
      auto& ids = by_hlc[h];
      if (ids.size() <= rarest) continue;
      // A seeded order; the first `rarest` stay. Duplicates get distinct keys by position.
      std::vector<std::pair<std::uint64_t, std::size_t>> keyed;
      for (std::size_t i : ids)
        keyed.emplace_back(item_hash(o.seed, kHlcOrder, key(kept[i]), i), i);
      std::sort(keyed.begin(), keyed.end());
      for (std::size_t k = rarest; k < keyed.size(); ++k) drop[keyed[k].second] = true;
    }
    std::vector<std::pair<std::size_t, std::size_t>> balanced;
    for (std::size_t i = 0; i < kept.size(); ++i)
      if (!drop[i]) balanced.push_back(kept[i]);
    kept = std::move(balanced);
  }
  std::vector<IndexItem> chosen;
  for (const auto& [begin, end] : kept)
    for (std::size_t i = begin; i < end; ++i) chosen.push_back(items[i]);
  return finish_augment(std::move(chosen), o);
}
// The recording as set.json names it: relative to the set folder, so that a set moved together
// with its recording still finds it (symbolic links resolved first, so that ".." means what it
// says); the absolute path when there is no relative one.
std::string source_relative_to(const std::string& recording_dir, const std::string& set_dir) {
  const fs::path rec = fs::weakly_canonical(fs::absolute(recording_dir));
  const fs::path set = fs::weakly_canonical(fs::absolute(set_dir));
  const fs::path rel = rec.lexically_relative(set);
  return rel.empty() ? rec.string() : rel.string();
}

// The share of samples whose steering counts as small for the balance: the expert's (centre)
// label, or with per_camera_balance the sample's own shifted label.
double small_share(const std::vector<IndexItem>& items, const std::vector<EpisodeRecord>& episodes,
                   const PrepareOptions& o) {
  if (items.empty()) return 0;
  std::size_t n = 0;
  for (const IndexItem& it : items) {
    const double steer =
        o.per_camera_balance ? static_cast<double>(it.steer) : target_row(episodes, it).steer;
    n += std::abs(steer) < o.small_steer ? 1 : 0;
  }
  return static_cast<double>(n) / static_cast<double>(items.size());
}

}  // namespace

PrepareResult prepare_training_set(const std::string& recording_dir, const PrepareOptions& o) {
  validate(o);
  PrepareResult result;
  RecordingOptions ro;
  ro.skip_bad = o.skip_bad;
  ro.check_images = true;
  ro.threads = o.threads;
  const std::vector<EpisodeRecord> episodes = load_recording(recording_dir, ro, result.bad);
  if (o.red_light_horizon_m > 0)
    for (const EpisodeRecord& ep : episodes)
      for (const LogRow& row : ep.rows)
        if (row.traffic_light != 0 && row.light_distance_m < 0)
          fail(ErrorCode::kFormat,
               ep.dir + "/log.csv: frame " + std::to_string(row.frame) +
                   " has a traffic light but no light_distance_m (recorded before the column "
                   "existed): collect it again, or prepare with red light horizon 0");
  const std::vector<bool> is_train = split_episodes(episodes.size(), o);
  for (bool t : is_train) (t ? result.train_episodes : result.val_episodes) += 1;

  std::vector<IndexItem> samples = camera_items(episodes, is_train, o, 1);
  result.small_steer_share_before = small_share(samples, episodes, o);
  samples =
      balance_and_augment(std::move(samples), episodes, o, nullptr, &result.braking_observations);
  result.small_steer_share_after = small_share(samples, episodes, o);
  std::vector<IndexItem> sequences =
      balance_and_augment(camera_items(episodes, is_train, o, o.sequence_length), episodes, o,
                          &result.keyframe_windows);
  for (const IndexItem& it : samples) (it.train ? result.train_samples : result.val_samples) += 1;
  for (const IndexItem& it : sequences)
    (it.train ? result.train_sequences : result.val_sequences) += 1;

  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) fail(ErrorCode::kIo, o.out + ": cannot create the folder: " + ec.message());
  const fs::path out(o.out);
  write_file_atomic((out / kSamplesFile).string(), index_csv(samples, episodes));
  write_file_atomic((out / kSequencesFile).string(), index_csv(sequences, episodes));

  std::string train_names = "[", val_names = "[";
  for (std::size_t e = 0; e < episodes.size(); ++e) {
    std::string& list = is_train[e] ? train_names : val_names;
    list += (list.size() > 1 ? ", " : "") + json_quote(episodes[e].name);
  }
  const std::string options = JsonObject()
                                  .add("side_cameras", o.side_cameras)
                                  .add("side_steer_shift", o.side_steer_shift)
                                  .add("augment", o.augment)
                                  .add("include_noisy", o.include_noisy)
                                  .add("small_steer", o.small_steer)
                                  .add("small_steer_keep", o.small_steer_keep)
                                  .add("large_steer", o.large_steer)
                                  .add("large_steer_copies", o.large_steer_copies)
                                  .add("balance_hlc", o.balance_hlc)
                                  .add("stationary_keep", o.stationary_keep)
                                  .add("train_share", o.train_share)
                                  .add("sequence_length", o.sequence_length)
                                  .add("sequence_interval", o.sequence_interval)
                                  .add("seed", o.seed)
                                  .add("red_light_horizon_m", o.red_light_horizon_m)
                                  .add("light_input", nn::light_input_name(o.light_input))
                                  .add("per_camera_balance", o.per_camera_balance)
                                  .add("start_windows", o.start_windows)
                                  .add("keyframe_copies", o.keyframe_copies)
                                  .add("keyframe_change", o.keyframe_change)
                                  .add("brake_copies", o.brake_copies)
                                  .str();
  const render::CameraSpec& cam = episodes.front().meta.cameras.front();
  const std::string summary = prepare_result_json(result);
  const std::string set =
      JsonObject()
          .add_raw("summary", summary)
          .add("source", source_relative_to(recording_dir, o.out))
          .add("source_absolute", fs::weakly_canonical(fs::absolute(recording_dir)).string())
          .add("image_width", cam.width)
          .add("image_height", cam.height)
          .add("red_light_horizon_m", o.red_light_horizon_m)
          .add("light_input", nn::light_input_name(o.light_input))
          .add_raw("train_episodes", train_names + "]")
          .add_raw("val_episodes", val_names + "]")
          .add_raw("options", options)
          .str() +
      "\n";
  write_file_atomic((out / kSetFile).string(), set);
  return result;
}

std::string prepare_result_json(const PrepareResult& r) {
  return JsonObject()
      .add("train_samples", r.train_samples)
      .add("val_samples", r.val_samples)
      .add("train_sequences", r.train_sequences)
      .add("val_sequences", r.val_sequences)
      .add("train_episodes", r.train_episodes)
      .add("val_episodes", r.val_episodes)
      .add("small_steer_share_before", r.small_steer_share_before)
      .add("small_steer_share_after", r.small_steer_share_after)
      .add("keyframe_windows", r.keyframe_windows)
      .add("braking_observations", r.braking_observations)
      .add("skipped_episodes", r.bad.skipped_episodes)
      .add("skipped_rows", r.bad.skipped_rows)
      .add("skipped_frames", r.bad.skipped_frames)
      .str();
}

}  // namespace e2e::data
