// Where a training set finds its recording: set.json names it relative to the set folder, so a set
// and its recording moved together still load; sets holding an absolute path (older ones) still
// load; a set moved on its own falls back to the absolute path recorded beside the relative one.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/base/atomic_file.hpp"
#include "core/base/error.hpp"
#include "core/base/file_read.hpp"
#include "core/data/batch_reader.hpp"
#include "core/data/json_text.hpp"
#include "core/data/prepare.hpp"
#include "core/data/training_set.hpp"
#include "tests/dataset/synthetic_recording.hpp"

namespace e2e::data {
namespace {

namespace fs = std::filesystem;
using testing::fresh_dir;
using testing::SyntheticOptions;
using testing::write_synthetic_recording;

// ROOT/a/rec and its set ROOT/a/set.
fs::path prepared_pair(const fs::path& root) {
  SyntheticOptions so;
  so.episodes = 3;
  so.frames = 20;
  fs::create_directories(root / "a" / "rec");
  write_synthetic_recording((root / "a" / "rec").string(), so);
  PrepareOptions o;
  o.out = (root / "a" / "set").string();
  prepare_training_set((root / "a" / "rec").string(), o);
  return root / "a";
}

JsonValue set_json(const fs::path& set) {
  const std::string path = (set / "set.json").string();
  return parse_json(read_file(path), path);
}

// The set's first batch, read from its images.
int first_batch_count(const fs::path& set) {
  BatchReaderOptions o;
  o.batch_size = 4;
  BatchReader reader(load_training_set(set.string()), o);
  Batch b;
  reader.next(b);
  return b.count;
}

TEST(SetLocation, SourceIsRelativeAndASetMovedWithItsRecordingLoads) {
  const fs::path root = fresh_dir("root");
  const fs::path a = prepared_pair(root);
  const JsonValue v = set_json(a / "set");
  EXPECT_EQ(v.at("source", "").as_string(""), "../rec");
  EXPECT_EQ(v.at("source_absolute", "").as_string(""), fs::weakly_canonical(a / "rec").string());

  fs::rename(a, root / "b");
  const auto set = load_training_set((root / "b" / "set").string());
  EXPECT_EQ(fs::weakly_canonical(set->source), fs::weakly_canonical(root / "b" / "rec"));
  ASSERT_EQ(set->episodes.size(), 3u);
  EXPECT_EQ(fs::path(set->episodes[0].dir).parent_path(), fs::path(set->source));
  EXPECT_EQ(first_batch_count(root / "b" / "set"), 4);
}

TEST(SetLocation, ASetHoldingAnAbsolutePathStillLoads) {
  const fs::path root = fresh_dir("root");
  const fs::path a = prepared_pair(root);
  const std::string path = (a / "set" / "set.json").string();
  // The set.json of an older set: "source" absolute, no "source_absolute".
  const std::string abs = fs::weakly_canonical(a / "rec").string();
  std::string text = read_file(path);
  const std::string rel = "\"source\": \"../rec\"";
  ASSERT_NE(text.find(rel), std::string::npos) << text;
  text.replace(text.find(rel), rel.size(), "\"source\": " + json_quote(abs));
  const std::size_t extra = text.find(", \"source_absolute\"");
  ASSERT_NE(extra, std::string::npos);
  text.erase(extra, text.find(',', extra + 2) - extra);
  write_file_atomic(path, text);
  ASSERT_FALSE(set_json(a / "set").has("source_absolute"));

  fs::rename(a / "set", root / "elsewhere");
  const auto set = load_training_set((root / "elsewhere").string());
  EXPECT_EQ(set->source, abs);
  EXPECT_EQ(first_batch_count(root / "elsewhere"), 4);
}

TEST(SetLocation, ASetMovedWithoutItsRecordingFallsBackToTheAbsolutePath) {
  const fs::path root = fresh_dir("root");
  const fs::path a = prepared_pair(root);
  fs::create_directories(root / "c");
  fs::rename(a / "set", root / "c" / "set");  // root/c/rec does not exist
  const auto set = load_training_set((root / "c" / "set").string());
  EXPECT_EQ(set->source, fs::weakly_canonical(a / "rec").string());
  EXPECT_EQ(first_batch_count(root / "c" / "set"), 4);

  fs::rename(a / "rec", root / "gone");  // now neither path leads to it
  try {
    load_training_set((root / "c" / "set").string());
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kIo);
    const std::string what = e.what();
    EXPECT_NE(what.find("set.json: the recording is missing"), std::string::npos) << what;
    EXPECT_NE(what.find((root / "c" / "rec").string()), std::string::npos) << what;
    EXPECT_NE(what.find((a / "rec").string()), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace e2e::data
