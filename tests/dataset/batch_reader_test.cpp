#include "core/data/batch_reader.hpp"

#include <gtest/gtest.h>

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

std::string prepared_set() {
  PrepareOptions o;
  o.out = fresh_dir("set");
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
