// Training sets and episode metadata that the set.json fuzz target (tests/fuzz/fuzz_set_json.cpp)
// and the reading of its code found to break the readers: each must now be a clean Error that
// names the file and the field.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/base/atomic_file.hpp"
#include "core/base/error.hpp"
#include "core/data/episode_meta.hpp"
#include "core/data/training_set.hpp"
#include "tests/dataset/synthetic_recording.hpp"

namespace e2e::data {
namespace {

namespace fs = std::filesystem;

// ROOT/rec (one synthetic 40x24 episode) and ROOT/set with `set_json` and empty indexes.
fs::path set_with(const std::string& set_json) {
  const fs::path root = testing::fresh_dir("root");
  testing::SyntheticOptions so;
  so.episodes = 1;
  so.frames = 4;
  fs::create_directories(root / "rec");
  testing::write_synthetic_recording((root / "rec").string(), so);
  fs::create_directories(root / "set");
  const std::string header =
      "split,episode,camera,augment,augment_seed,frames,steer,throttle,brake\n";
  write_file_atomic((root / "set" / "set.json").string(), set_json);
  write_file_atomic((root / "set" / "samples.csv").string(), header);
  write_file_atomic((root / "set" / "sequences.csv").string(), header);
  return root / "set";
}

// The Error load_training_set gives, as its message.
std::string load_error(const fs::path& set, ErrorCode code) {
  try {
    load_training_set(set.string());
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), code) << e.what();
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an e2e::Error: " << e.what();
    return {};
  }
  ADD_FAILURE() << "the set loaded";
  return {};
}

void expect_contains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << text;
}

TEST(SetJsonFuzzFindings, TheSyntheticSetLoads) {
  const auto set = load_training_set(
      set_with(R"({"source": "../rec", "image_width": 40, "image_height": 24})").string());
  EXPECT_EQ(set->episodes.size(), 1u);
  EXPECT_EQ(set->width, 40);
}

// fuzz_set_json: a "source" whose name is longer than the file system allows made
// std::filesystem::exists throw std::filesystem::filesystem_error ("File name too long"), past
// every caller that catches e2e::Error (the C ABI answered E2E_ERR_INTERNAL).
TEST(SetJsonFuzzFindings, ASourceNameTooLongIsAnIoError) {
  const std::string name(300, 'a');
  const fs::path set =
      set_with(R"({"source": "../)" + name + R"(", "image_width": 40, "image_height": 24})");
  const std::string what = load_error(set, ErrorCode::kIo);
  expect_contains(what, "set.json source: ");
  expect_contains(what, "File name too long");
  const fs::path fallback = set_with(R"({"source": "../moved", "source_absolute": "/)" + name +
                                     R"(", "image_width": 40, "image_height": 24})");
  expect_contains(load_error(fallback, ErrorCode::kIo), "set.json source_absolute: ");
}

// image_width was read as an int64 and cast to int: 2^32 + 40 read as 40 and the set loaded.
TEST(SetJsonFuzzFindings, AnImageSizeOutOfRangeIsAFormatError) {
  const std::string what =
      load_error(set_with(R"({"source": "../rec", "image_width": 4294967336, "image_height": 24})"),
                 ErrorCode::kFormat);
  expect_contains(what,
                  "set.json image_width: expected an integer from 1 to 65536, got 4294967336");
  expect_contains(load_error(set_with(R"({"source": "../rec", "image_width": 40,)"
                                      R"( "image_height": 0})"),
                             ErrorCode::kFormat),
                  "set.json image_height: expected an integer from 1 to 65536, got 0");
}

// A negative or huge red-light horizon was taken as it was, and training then wrote it into a
// checkpoint's model spec, which no reader loads (red_light_horizon is above 0, at most 1000).
TEST(SetJsonFuzzFindings, ARedLightHorizonOutOfRangeIsAFormatError) {
  const std::string what =
      load_error(set_with(R"({"source": "../rec", "image_width": 40,)"
                          R"( "image_height": 24, "red_light_horizon_m": -3})"),
                 ErrorCode::kFormat);
  expect_contains(what,
                  "set.json red_light_horizon_m: expected 0 (none) or metres up to 1000, got -3");
}

// meta.json's camera sizes were cast to int the same way.
TEST(SetJsonFuzzFindings, AMetaCameraSizeOutOfRangeIsAFormatError) {
  const fs::path dir = testing::fresh_dir("meta");
  EpisodeMeta m;
  render::CameraSpec cam;
  cam.name = "center";
  cam.width = 40;
  cam.height = 24;
  m.cameras.push_back(cam);
  std::string text = meta_json(m);
  const std::string width = "\"width\": 40";
  ASSERT_NE(text.find(width), std::string::npos) << text;
  text.replace(text.find(width), width.size(), "\"width\": 4294967336");
  const std::string path = (fs::path(dir) / "meta.json").string();
  write_file_atomic(path, text);
  try {
    read_meta(path);
    FAIL() << "read";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kFormat);
    expect_contains(e.what(), "meta.json cameras.width: expected an integer from 1 to 65536");
  }
}

}  // namespace
}  // namespace e2e::data
