// The decoded-image cache: the same batches as decoding, checked against its set, built whole
// or not at all.
#include "core/data/pixel_cache.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/base/error.hpp"
#include "core/base/file_read.hpp"
#include "core/data/batch_reader.hpp"
#include "core/data/prepare.hpp"
#include "core/data/recording_layout.hpp"
#include "tests/dataset/synthetic_recording.hpp"

namespace e2e::data {
namespace {

namespace fs = std::filesystem;
using testing::fresh_dir;
using testing::write_synthetic_recording;

std::string prepared_set(const std::string& name) {
  PrepareOptions o;
  o.out = fresh_dir(name);
  prepare_training_set(write_synthetic_recording(fresh_dir(name + "_rec")), o);
  return o.out;
}

// Every batch of an epoch, in order.
std::vector<Batch> epoch(const std::shared_ptr<const TrainingSet>& set, bool sequences,
                         std::shared_ptr<const PixelCache> cache) {
  BatchReaderOptions o;
  o.sequences = sequences;
  o.batch_size = 16;
  o.seed = 4;
  o.pixel_cache = std::move(cache);
  BatchReader reader(set, o);
  std::vector<Batch> out;
  std::int64_t items = 0;
  while (items < reader.items()) {
    out.emplace_back();
    reader.next(out.back());
    items += out.back().count;
  }
  return out;
}

TEST(PixelCache, BatchesAreTheDecodedOnesAugmentedAlike) {
  const std::string dir = prepared_set("cache_same");
  const auto set = load_training_set(dir);
  EXPECT_EQ(PixelCache::open(*set), nullptr);  // none yet
  PixelCache::build(*set, 2);
  std::shared_ptr<const PixelCache> cache = PixelCache::open(*set);
  ASSERT_NE(cache, nullptr);
  EXPECT_GT(cache->frames(), 0u);
  bool augmented = false;
  for (const IndexItem& it : set->samples) augmented = augmented || it.augment != 0;
  EXPECT_TRUE(augmented);  // the comparison covers augmented copies
  for (const bool sequences : {false, true}) {
    const std::vector<Batch> decoded = epoch(set, sequences, nullptr);
    const std::vector<Batch> cached = epoch(set, sequences, cache);
    ASSERT_EQ(decoded.size(), cached.size());
    for (std::size_t b = 0; b < decoded.size(); ++b) {
      EXPECT_EQ(decoded[b].images, cached[b].images) << "batch " << b << " sequences " << sequences;
      EXPECT_EQ(decoded[b].targets, cached[b].targets);
    }
  }
  // The cache is read, not the PNGs: with them gone the same batches still come.
  const std::vector<Batch> before = epoch(set, false, cache);
  for (const auto& ep : set->episodes) fs::remove_all(ep.dir + "/images");
  const std::vector<Batch> after = epoch(set, false, cache);
  ASSERT_EQ(before.size(), after.size());
  for (std::size_t b = 0; b < before.size(); ++b) EXPECT_EQ(before[b].images, after[b].images) << b;
}

TEST(PixelCache, AStaleOrBrokenCacheIsNotUsed) {
  const std::string dir = prepared_set("cache_stale");
  auto set = load_training_set(dir);
  PixelCache::build(*set, 1);
  // The set prepared again (its set.json changes): the old cache is someone else's.
  {
    std::string json = read_file(dir + "/set.json");
    std::ofstream(dir + "/set.json") << json << " ";
  }
  EXPECT_EQ(PixelCache::open(*set), nullptr);
  // A truncated file is an error naming it.
  fs::resize_file(PixelCache::path(dir), 100);
  try {
    PixelCache::open(*set);
    FAIL() << "a truncated cache was opened";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kFormat);
    EXPECT_NE(std::string(e.what()).find("pixels.cache"), std::string::npos) << e.what();
  }
}

TEST(PixelCache, AMissingImageLeavesNoCacheBehind) {
  const std::string dir = prepared_set("cache_missing");
  const auto set = load_training_set(dir);
  const auto& ep = set->episodes.front();
  fs::remove(ep.dir + "/" + image_file(ep.rows.front().frame, ep.meta.cameras.front().name));
  try {
    PixelCache::build(*set, 2);
    FAIL() << "built over a missing image";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing image"), std::string::npos) << e.what();
  }
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string().find("pixels.cache"), std::string::npos)
        << entry.path();
}

}  // namespace
}  // namespace e2e::data
