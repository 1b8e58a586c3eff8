#include "core/data/episode_recorder.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <span>

#include "core/base/error.hpp"
#include "core/base/file_read.hpp"
#include "core/data/recording.hpp"
#include "tests/dataset/synthetic_recording.hpp"

namespace e2e::data {
namespace {

namespace fs = std::filesystem;

std::vector<render::CameraSpec> tiny_rig() {
  std::vector<render::CameraSpec> cams = render::paper_camera_rig();
  for (auto& c : cams) {
    c.width = 8;
    c.height = 4;
  }
  return cams;
}

void add_frames(EpisodeRecorder& rec, int n) {
  std::vector<std::uint8_t> a(8 * 4 * 3, 10), b(8 * 4 * 3, 100), c(8 * 4 * 3, 200);
  const std::array<std::span<std::uint8_t>, 3> images{a, b, c};
  for (int f = 0; f < n; ++f) {
    LogRow row;
    row.frame = 2 * f;
    row.town = "town2";
    row.weather = "ClearNoon";
    rec.add_frame(row, images);
  }
}

TEST(EpisodeRecorder, EpisodeAppearsOnlyWhenCommitted) {
  const std::string root = testing::fresh_dir("root");
  PngWriteQueue writer(2, 1, 4);
  {
    EpisodeRecorder rec(root, "ep00000", tiny_rig(), writer);
    add_frames(rec, 5);
    EXPECT_TRUE(fs::exists(root + "/.tmp-ep00000/images"));
    EXPECT_FALSE(fs::exists(root + "/ep00000"));
    EpisodeMeta meta;
    meta.town = "town2";
    meta.weather = "ClearNoon";
    meta.cameras = tiny_rig();
    meta.software_version = "test";
    meta.end = "frame_budget";
    EXPECT_EQ(rec.commit(meta), root + "/ep00000");
    EXPECT_THROW(rec.commit(meta), Error);
  }
  EXPECT_FALSE(fs::exists(root + "/.tmp-ep00000"));
  EXPECT_EQ(read_meta(root + "/ep00000/meta.json").frames, 5);
  EXPECT_TRUE(check_png_file(root + "/ep00000/images/000008_right.png").empty());
  BadDataReport bad;
  RecordingOptions o;
  o.check_images = true;
  const auto episodes = load_recording(root, o, bad);
  ASSERT_EQ(episodes.size(), 1u);
  EXPECT_EQ(episodes[0].rows.size(), 5u);
  EXPECT_EQ(episodes[0].rows[4].frame, 8);
}

TEST(EpisodeRecorder, AbandonedEpisodeLeavesNothing) {
  const std::string root = testing::fresh_dir("root");
  PngWriteQueue writer(1, 1, 2);
  {
    EpisodeRecorder rec(root, "ep00003", tiny_rig(), writer);
    add_frames(rec, 7);
  }
  EXPECT_TRUE(fs::is_empty(root));
}

TEST(EpisodeRecorder, UnwritableImageIsAnIoErrorNamingIt) {
  const std::string root = testing::fresh_dir("root");
  PngWriteQueue writer(1, 1, 2);
  EpisodeRecorder rec(root, "ep00000", tiny_rig(), writer);
  fs::remove_all(root + "/.tmp-ep00000/images");
  add_frames(rec, 1);
  try {
    rec.commit(EpisodeMeta{});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kIo);
    EXPECT_NE(std::string(e.what()).find("000000_left.png"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace e2e::data
