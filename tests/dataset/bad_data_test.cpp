// Bad data in a recording: each kind is an error naming the file (and the log line), and with
// skip_bad it is counted and left out.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/base/error.hpp"
#include "core/data/prepare.hpp"
#include "core/data/recording.hpp"
#include "tests/dataset/synthetic_recording.hpp"

namespace e2e::data {
namespace {

namespace fs = std::filesystem;
using testing::fresh_dir;
using testing::SyntheticOptions;
using testing::write_synthetic_recording;

std::string small_recording() {
  SyntheticOptions o;
  o.episodes = 2;
  o.frames = 10;
  return write_synthetic_recording(fresh_dir("rec"), o);
}

std::string error_of(const std::string& dir, bool check_images, ErrorCode expected) {
  RecordingOptions o;
  o.check_images = check_images;
  BadDataReport report;
  try {
    load_recording(dir, o, report);
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), expected) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return {};
}

BadDataReport skipped(const std::string& dir, std::size_t* rows = nullptr) {
  RecordingOptions o;
  o.check_images = true;
  o.skip_bad = true;
  BadDataReport report;
  const auto episodes = load_recording(dir, o, report);
  if (rows) {
    *rows = 0;
    for (const auto& ep : episodes) *rows += ep.rows.size();
  }
  return report;
}

void replace_line(const std::string& path, int line, const std::string& text) {
  std::ifstream in(path);
  std::string all, l;
  for (int n = 1; std::getline(in, l); ++n) all += (n == line ? text : l) + "\n";
  in.close();
  std::ofstream(path) << all;
}

TEST(BadData, MissingMetaJsonNamesTheFile) {
  const std::string dir = small_recording();
  fs::remove(dir + "/ep00001/meta.json");
  const std::string e = error_of(dir, false, ErrorCode::kIo);
  EXPECT_NE(e.find(dir + "/ep00001/meta.json: missing meta.json"), std::string::npos) << e;
  const BadDataReport r = skipped(dir);
  EXPECT_EQ(r.skipped_episodes, 1);
}

// A recording folder that cannot be listed is an Error naming it (std::filesystem_error got past
// every e2e handler before). The folder is made unlistable by the process's open-file limit
// (opendir needs a descriptor), which stops root too, unlike the folder's permissions: the soft
// limit is lowered to the lowest free descriptor for the call and put back after it.
TEST(BadData, AnUnreadableRecordingFolderIsAnIoErrorNamingIt) {
#ifdef __SANITIZE_ADDRESS__
  // The sanitizer build (ASan with UBSan): UBSan's check of the Error's construction opens a
  // pipe to test that the object's memory is readable, and with no descriptor free it reports
  // the valid object as having an invalid vptr and stops the process. The Release stage runs it.
  GTEST_SKIP() << "needs every file descriptor, which UBSan's own checks take";
#endif
  const std::string dir = small_recording();
  rlimit before{};
  ASSERT_EQ(getrlimit(RLIMIT_NOFILE, &before), 0);
  const int lowest_free = dup(0);
  ASSERT_GE(lowest_free, 0);
  close(lowest_free);
  rlimit none_left = before;
  none_left.rlim_cur = static_cast<rlim_t>(lowest_free);
  ASSERT_EQ(setrlimit(RLIMIT_NOFILE, &none_left), 0);
  std::string e;
  try {
    RecordingOptions o;
    BadDataReport r;
    load_recording(dir, o, r);
  } catch (const Error& err) {
    e = std::string(err.what()) + (err.code() == ErrorCode::kIo ? "" : " (not kIo)");
  } catch (...) {
    e = "another exception than e2e::Error";
  }
  ASSERT_EQ(setrlimit(RLIMIT_NOFILE, &before), 0);
  EXPECT_NE(e.find(dir + ": cannot list the recording folder"), std::string::npos) << e;
  EXPECT_EQ(e.find("(not kIo)"), std::string::npos) << e;
}

TEST(BadData, MalformedRowNamesFileAndLine) {
  const std::string dir = small_recording();
  replace_line(dir + "/ep00000/log.csv", 5, "3,0.15,town2,ClearNoon,zero,0.5");
  const std::string e = error_of(dir, false, ErrorCode::kFormat);
  EXPECT_NE(e.find(dir + "/ep00000/log.csv:5: "), std::string::npos) << e;
  std::size_t rows = 0;
  const BadDataReport r = skipped(dir, &rows);
  EXPECT_EQ(r.skipped_rows, 1);
  EXPECT_EQ(rows, 19u);
  ASSERT_FALSE(r.problems.empty());
  EXPECT_NE(r.problems[0].find("log.csv:5"), std::string::npos);
}

TEST(BadData, CutOffLastRowIsMalformed) {
  const std::string dir = small_recording();
  const std::string log = dir + "/ep00001/log.csv";
  fs::resize_file(log, fs::file_size(log) - 20);
  const std::string e = error_of(dir, false, ErrorCode::kFormat);
  EXPECT_NE(e.find(log + ":11: "), std::string::npos) << e;
}

TEST(BadData, MissingImageNamesTheImageAndLogLine) {
  const std::string dir = small_recording();
  fs::remove(dir + "/ep00000/images/000004_right.png");
  const std::string e = error_of(dir, true, ErrorCode::kIo);
  EXPECT_NE(e.find("ep00000/images/000004_right.png: missing image"), std::string::npos) << e;
  EXPECT_NE(e.find("ep00000/log.csv:6"), std::string::npos) << e;
  EXPECT_EQ(skipped(dir).skipped_frames, 1);
}

TEST(BadData, TruncatedImageIsAFormatError) {
  const std::string dir = small_recording();
  const std::string png = dir + "/ep00001/images/000002_center.png";
  fs::resize_file(png, fs::file_size(png) / 2);
  const std::string e = error_of(dir, true, ErrorCode::kFormat);
  EXPECT_NE(e.find(png + ": truncated image"), std::string::npos) << e;
  EXPECT_EQ(skipped(dir).skipped_frames, 1);
}

TEST(BadData, PrepareFailsOnBadDataAndSkipsItWhenAsked) {
  const std::string dir = small_recording();
  fs::remove(dir + "/ep00000/images/000004_right.png");
  PrepareOptions o;
  o.out = fresh_dir("set");
  o.sequence_length = 1;
  EXPECT_THROW(prepare_training_set(dir, o), Error);
  o.skip_bad = true;
  const PrepareResult r = prepare_training_set(dir, o);
  EXPECT_EQ(r.bad.skipped_frames, 1);
  EXPECT_GT(r.train_samples, 0);
}

TEST(BadData, FolderWithoutEpisodesIsAnError) {
  const std::string dir = fresh_dir("empty");
  const std::string e = error_of(dir, false, ErrorCode::kInvalidArg);
  EXPECT_NE(e.find("no recorded episodes"), std::string::npos);
  EXPECT_EQ(error_of(dir + "/nope", false, ErrorCode::kIo).find(dir + "/nope"), 0u);
}

}  // namespace
}  // namespace e2e::data
