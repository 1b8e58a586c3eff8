#include "core/data/batch_reader.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/base/error.hpp"
#include "core/data/augmentation.hpp"
#include "core/data/prepare.hpp"
#include "core/data/recording_layout.hpp"
#include "tests/dataset/synthetic_recording.hpp"

namespace e2e::data {
namespace {

using testing::fresh_dir;
using testing::write_synthetic_recording;

std::string prepared_set(nn::LightInput light_input = nn::LightInput::kRed) {
  PrepareOptions o;
  o.out = fresh_dir("set");
  o.light_input = light_input;
  prepare_training_set(write_synthetic_recording(fresh_dir("rec")), o);
  return o.out;
}

TEST(BatchReader, BatchesHoldImagesInputsAndTargetsAndWrapEpochs) {
  const auto set = load_training_set(prepared_set());
  BatchReaderOptions o;
  o.batch_size = 16;
  BatchReader reader(set, o);
  const std::int64_t items = reader.items();
  ASSERT_GT(items, 16);
  Batch b;
  std::int64_t seen = 0;
  int batches = 0;
  while (true) {
    reader.next(b);
    if (b.epoch > 0) break;
    ++batches;
    seen += b.count;
    EXPECT_EQ(b.images.size(), static_cast<std::size_t>(b.count) * 24 * 40 * 3);
    EXPECT_EQ(b.measurements.size(), static_cast<std::size_t>(b.count) * 3);
    EXPECT_EQ(b.targets.size(), static_cast<std::size_t>(b.count) * 3);
    for (int i = 0; i < b.count; ++i) {
      EXPECT_GE(b.hlc[static_cast<std::size_t>(i)], 0);
      EXPECT_LE(b.hlc[static_cast<std::size_t>(i)], 3);
      const float red = b.measurements[static_cast<std::size_t>(i) * 3 + 2];
      EXPECT_TRUE(red == 0.0f || red == 1.0f);
    }
  }
  EXPECT_EQ(seen, items);
  EXPECT_EQ(batches, static_cast<int>((items + 15) / 16));
}

TEST(BatchReader, SequencesHaveFiveStepsAndImagesMatchTheFiles) {
  const auto set = load_training_set(prepared_set());
  BatchReaderOptions o;
  o.sequences = true;
  o.batch_size = 4;
  o.shuffle = false;
  BatchReader reader(set, o);
  EXPECT_EQ(reader.steps(), 5);
  Batch b;
  reader.next(b);
  ASSERT_EQ(b.count, 4);
  EXPECT_EQ(b.images.size(), 4u * 5 * 24 * 40 * 3);
  // The first sequence's last image, decoded and transformed here, is what the reader gave.
  const IndexItem* first = nullptr;
  for (const IndexItem& it : set->sequences)
    if (it.train) {
      first = &it;
      break;
    }
  ASSERT_NE(first, nullptr);
  const EpisodeRecord& ep = set->episodes[static_cast<std::size_t>(first->episode)];
  cv::Mat bgr =
      cv::imread(ep.dir + "/" +
                 image_file(ep.rows[first->rows[4]].frame,
                            ep.meta.cameras[static_cast<std::size_t>(first->camera)].name));
  apply_augmentation(bgr, augmentation_from_id(first->augment), first->augment_seed);
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  const std::size_t bytes = 24 * 40 * 3;
  EXPECT_EQ(std::memcmp(rgb.data, b.images.data() + 4 * bytes, bytes), 0);
}

// Shared frames: every window of the split once per epoch, each distinct frame once per batch,
// and each step's frame the right image (the synthetic frames' colour names episode and frame).
TEST(BatchReader, SharedFramesHoldEachDistinctFrameOnce) {
  PrepareOptions po;
  po.out = fresh_dir("set");
  po.augment = false;
  prepare_training_set(write_synthetic_recording(fresh_dir("rec")), po);
  const auto set = load_training_set(po.out);
  BatchReaderOptions o;
  o.sequences = true;
  o.shared_frames = true;
  o.batch_size = 16;
  BatchReader reader(set, o);
  const std::size_t bytes = 24 * 40 * 3, steps = 5;
  Batch b;
  std::int64_t windows = 0, frames = 0;
  while (windows < reader.items()) {
    reader.next(b);
    ASSERT_EQ(b.epoch, 0);
    ASSERT_GT(b.frames, 0);
    ASSERT_EQ(b.frame_of.size(), static_cast<std::size_t>(b.count) * steps);
    ASSERT_EQ(b.images.size(), static_cast<std::size_t>(b.frames) * bytes);
    windows += b.count;
    frames += b.frames;
    std::vector<int> used(static_cast<std::size_t>(b.frames), 0);
    for (int i = 0; i < b.count; ++i) {
      int last_frame = -1, episode = -1;
      for (std::size_t s = 0; s < steps; ++s) {
        const std::int32_t f = b.frame_of[static_cast<std::size_t>(i) * steps + s];
        used[static_cast<std::size_t>(f)] = 1;
        const std::uint8_t* px = b.images.data() + static_cast<std::size_t>(f) * bytes;  // RGB
        const int e = (px[2] - 40) / 20;
        int frame = 0;
        while (frame < 255 && (frame * 7) % 255 != px[1]) ++frame;
        if (episode >= 0) {
          EXPECT_EQ(e, episode);
        }
        episode = e;
        // Three frames apart, or the episode's first repeated before it.
        if (last_frame > 0) {
          EXPECT_EQ(frame - last_frame, 3);
        }
        last_frame = frame;
        const EpisodeRecord& ep = set->episodes[static_cast<std::size_t>(e)];
        EXPECT_FLOAT_EQ(
            b.measurements[static_cast<std::size_t>(f) * 3],
            static_cast<float>(ep.rows[static_cast<std::size_t>(frame)].speed_kmh / 100));
      }
    }
    for (int u : used) EXPECT_EQ(u, 1);  // no frame is there for nothing
  }
  EXPECT_EQ(windows, reader.items());
  // Windows three apart share four of their five frames.
  EXPECT_LT(static_cast<double>(frames), 0.6 * static_cast<double>(windows * 5));
  reader.next(b);
  EXPECT_EQ(b.epoch, 1);
}

// The set's training samples in one unshuffled batch, with each sample's log row (in order).
std::pair<Batch, std::vector<const LogRow*>> whole_train_split(
    const std::shared_ptr<const TrainingSet>& set) {
  BatchReaderOptions o;
  o.batch_size = 4096;  // the whole split in one batch
  o.shuffle = false;
  BatchReader reader(set, o);
  std::vector<const LogRow*> rows;
  for (const IndexItem& it : set->samples)
    if (it.train)
      rows.push_back(&set->episodes[static_cast<std::size_t>(it.episode)].rows[it.rows[0]]);
  Batch b;
  reader.next(b);
  return {std::move(b), std::move(rows)};
}

// The red-light input is on for a red light within the set's horizon only (12 m by default).
TEST(BatchReader, RedLightInputFollowsTheSetsHorizon) {
  const auto set = load_training_set(prepared_set());
  ASSERT_EQ(set->red_light_horizon_m, 12.0);
  const auto [b, rows] = whole_train_split(set);
  int on = 0, red_beyond = 0;
  for (int i = 0; i < b.count; ++i) {
    const LogRow& row = *rows[static_cast<std::size_t>(i)];
    const bool want = row.traffic_light == 3 && row.light_distance_m <= 12.0;
    EXPECT_EQ(b.measurements[static_cast<std::size_t>(i) * 3 + 2], want ? 1.0f : 0.0f) << i;
    on += want ? 1 : 0;
    red_beyond += row.traffic_light == 3 && row.light_distance_m > 12.0 ? 1 : 0;
  }
  EXPECT_GT(on, 0);
  EXPECT_GT(red_beyond, 0);  // red lights further away are there, and read as 0
}

// A set prepared with light_input not_green gives 1 for yellow lights within the horizon too.
TEST(BatchReader, NotGreenLightInputMarksYellowWithinTheHorizon) {
  const auto set = load_training_set(prepared_set(nn::LightInput::kNotGreen));
  ASSERT_EQ(set->light_input, nn::LightInput::kNotGreen);
  const auto [b, rows] = whole_train_split(set);
  int yellow_on = 0, green_near = 0;
  for (int i = 0; i < b.count; ++i) {
    const LogRow& row = *rows[static_cast<std::size_t>(i)];
    const bool near = row.light_distance_m >= 0 && row.light_distance_m <= 12.0;
    const bool want = (row.traffic_light == 3 || row.traffic_light == 2) && near;
    EXPECT_EQ(b.measurements[static_cast<std::size_t>(i) * 3 + 2], want ? 1.0f : 0.0f) << i;
    yellow_on += want && row.traffic_light == 2 ? 1 : 0;
    green_near += row.traffic_light == 1 && near ? 1 : 0;
  }
  EXPECT_GT(yellow_on, 0);
  EXPECT_GT(green_near, 0);  // green lights within the horizon are there, and read as 0
}

TEST(BatchReader, MissingImageSurfacesFromNextNamingTheFile) {
  const std::string set_dir = prepared_set();
  const auto set = load_training_set(set_dir);
  for (const EpisodeRecord& ep : set->episodes) std::filesystem::remove_all(ep.dir + "/images");
  BatchReaderOptions o;
  BatchReader reader(set, o);
  Batch b;
  try {
    reader.next(b);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kIo);
    EXPECT_NE(std::string(e.what()).find(".png: missing image"), std::string::npos) << e.what();
  }
}

// The image of `it`'s step `k`.
std::string image_path(const TrainingSet& set, const IndexItem& it, std::size_t k) {
  const EpisodeRecord& ep = set.episodes[static_cast<std::size_t>(it.episode)];
  return ep.dir + "/" +
         image_file(ep.rows[it.rows[k]].frame,
                    ep.meta.cameras[static_cast<std::size_t>(it.camera)].name);
}

// After prepare, one left image is cut in half and (delete_one) one centre image deleted.
struct DamagedSet {
  std::shared_ptr<const TrainingSet> set;
  std::string deleted, truncated;
};

DamagedSet damaged_set(bool delete_one = true) {
  DamagedSet d;
  d.set = load_training_set(prepared_set());
  for (const IndexItem& it : d.set->samples) {
    if (!it.train) continue;
    const std::string path = image_path(*d.set, it, 0);
    const std::string& cam = d.set->episodes[static_cast<std::size_t>(it.episode)]
                                 .meta.cameras[static_cast<std::size_t>(it.camera)]
                                 .name;
    if (d.deleted.empty() && cam == "center") d.deleted = path;
    if (d.truncated.empty() && cam == "left") d.truncated = path;
  }
  EXPECT_FALSE(d.deleted.empty());
  EXPECT_FALSE(d.truncated.empty());
  if (delete_one)
    std::filesystem::remove(d.deleted);
  else
    d.deleted.clear();
  std::filesystem::resize_file(d.truncated, std::filesystem::file_size(d.truncated) / 2);
  return d;
}

// Train items that use `path`, or (empty path) either damaged image.
std::int64_t items_using(const DamagedSet& d, const std::vector<IndexItem>& items,
                         const std::string& path = {}) {
  std::int64_t n = 0;
  for (const IndexItem& it : items) {
    if (!it.train) continue;
    bool uses = false;
    for (std::size_t k = 0; k < it.rows.size(); ++k) {
      const std::string p = image_path(*d.set, it, k);
      uses = uses || (path.empty() ? p == d.deleted || p == d.truncated : p == path);
    }
    n += uses ? 1 : 0;
  }
  return n;
}

TEST(BatchReader, SkipBadLeavesOutItemsWhoseImagesWentBadAndCountsEachOnce) {
  const DamagedSet d = damaged_set();
  for (const bool sequences : {false, true}) {
    const std::vector<IndexItem>& all = sequences ? d.set->sequences : d.set->samples;
    const std::int64_t bad = items_using(d, all);
    ASSERT_GT(bad, 0) << sequences;
    BatchReaderOptions o;
    o.sequences = sequences;
    o.batch_size = 8;
    o.skip_bad = true;
    BatchReader reader(d.set, o);
    const std::int64_t items = reader.items();
    std::array<std::int64_t, 2> served{}, skipped{};
    Batch b;
    while (true) {
      reader.next(b);
      if (b.epoch > 1) break;
      ASSERT_GT(b.count, 0);
      ASSERT_LE(b.count + b.skipped, 8);
      EXPECT_EQ(b.images.size(), static_cast<std::size_t>(b.count) * reader.steps() * 24 * 40 * 3);
      EXPECT_EQ(b.targets.size(), static_cast<std::size_t>(b.count) * 3);
      served[static_cast<std::size_t>(b.epoch)] += b.count;
      skipped[static_cast<std::size_t>(b.epoch)] += b.skipped;
    }
    EXPECT_EQ(served[0], items - bad) << sequences;
    EXPECT_EQ(served[1], items - bad) << sequences;
    EXPECT_EQ(skipped[0], bad) << sequences;
    EXPECT_EQ(skipped[1], 0) << sequences;  // known bad items are not drawn again
    EXPECT_EQ(reader.skipped_items(), bad) << sequences;
    std::string problems;
    for (const std::string& m : reader.skipped_problems()) problems += m + "\n";
    // Each damaged image its items use is named with what is wrong with it.
    EXPECT_EQ(problems.find(d.deleted + ": missing image") != std::string::npos,
              items_using(d, all, d.deleted) > 0)
        << problems;
    EXPECT_EQ(problems.find(d.truncated + ": cannot decode") != std::string::npos,
              items_using(d, all, d.truncated) > 0)
        << problems;
  }
}

TEST(BatchReader, SkipBadKeepsTheGoodItemsImagesInputsAndTargetsTogether) {
  const DamagedSet d = damaged_set();
  BatchReaderOptions o;
  o.batch_size = 65536;  // the whole split in one batch, in index order
  o.shuffle = false;
  o.skip_bad = true;
  BatchReader reader(d.set, o);
  Batch b;
  reader.next(b);
  std::vector<const IndexItem*> good;
  for (const IndexItem& it : d.set->samples) {
    const std::string path = image_path(*d.set, it, 0);
    if (it.train && path != d.deleted && path != d.truncated) good.push_back(&it);
  }
  ASSERT_EQ(b.count, static_cast<int>(good.size()));
  for (std::size_t i = 0; i < good.size(); ++i) {
    EXPECT_EQ(b.targets[i * 3], good[i]->steer) << i;
    const EpisodeRecord& ep = d.set->episodes[static_cast<std::size_t>(good[i]->episode)];
    EXPECT_EQ(b.hlc[i], ep.rows[good[i]->rows[0]].hlc) << i;
  }
  const IndexItem& last = *good.back();
  cv::Mat bgr = cv::imread(image_path(*d.set, last, 0));
  apply_augmentation(bgr, augmentation_from_id(last.augment), last.augment_seed);
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  const std::size_t bytes = 24 * 40 * 3;
  EXPECT_EQ(std::memcmp(rgb.data, b.images.data() + (good.size() - 1) * bytes, bytes), 0);
}

TEST(BatchReader, TruncatedImageWithoutSkipBadIsAFormatErrorNamingIt) {
  const DamagedSet d = damaged_set(/*delete_one=*/false);
  BatchReaderOptions o;
  o.batch_size = 65536;
  BatchReader reader(d.set, o);
  Batch b;
  try {
    reader.next(b);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kFormat);
    EXPECT_EQ(std::string(e.what()).find(d.truncated + ": cannot decode the PNG"), 0u) << e.what();
  }
}

TEST(BatchReader, SkipBadWithEveryImageGoneIsStillAnError) {
  const auto set = load_training_set(prepared_set());
  for (const EpisodeRecord& ep : set->episodes) std::filesystem::remove_all(ep.dir + "/images");
  BatchReaderOptions o;
  o.skip_bad = true;
  BatchReader reader(set, o);
  Batch b;
  try {
    reader.next(b);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kIo);
    EXPECT_NE(std::string(e.what()).find("every item of the split has a bad image"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(reader.skipped_items(), reader.items());
}

TEST(BatchReader, MissingSetJsonIsAnIoError) {
  try {
    load_training_set(fresh_dir("noset"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kIo);
    EXPECT_NE(std::string(e.what()).find("set.json"), std::string::npos);
  }
}

TEST(Augmentation, SameSeedSameImageAndEveryKindChangesIt) {
  cv::Mat base(36, 60, CV_8UC3);
  cv::randu(base, 0, 255);
  for (int id = 1; id < kAugmentationKinds; ++id) {
    cv::Mat a = base.clone(), b = base.clone(), c = base.clone();
    apply_augmentation(a, augmentation_from_id(id), 7);
    apply_augmentation(b, augmentation_from_id(id), 7);
    apply_augmentation(c, augmentation_from_id(id), 8);
    EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0) << augmentation_name(augmentation_from_id(id));
    EXPECT_GT(cv::norm(a, base, cv::NORM_L1), 0.0) << augmentation_name(augmentation_from_id(id));
    EXPECT_GT(cv::norm(a, c, cv::NORM_L1), 0.0) << augmentation_name(augmentation_from_id(id));
  }
  EXPECT_THROW(augmentation_from_id(6), Error);
}

}  // namespace
}  // namespace e2e::data
