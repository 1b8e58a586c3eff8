// The recorder's PNG encoder: every image decodes (with OpenCV's libpng) to exactly what was
// encoded, for flat, gradient, noisy and odd-sized images and at every level; flat areas
// compress; a file that cannot be written is an error naming it.
#include "core/data/png_encoder.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "core/base/error.hpp"
#include "core/data/recording.hpp"
#include "tests/dataset/synthetic_recording.hpp"

namespace e2e::data {
namespace {

// Encodes the RGB image and decodes the file; the decoded RGB.
cv::Mat round_trip(const cv::Mat& rgb, std::size_t* file_bytes = nullptr) {
  std::vector<std::uint8_t> file;
  encode_png_rgb(std::span<const std::uint8_t>(rgb.data, rgb.total() * 3), rgb.cols, rgb.rows,
                 file);
  if (file_bytes) *file_bytes = file.size();
  const cv::Mat bgr = cv::imdecode(file, cv::IMREAD_COLOR);
  cv::Mat out;
  if (!bgr.empty()) cv::cvtColor(bgr, out, cv::COLOR_BGR2RGB);
  return out;
}

void expect_lossless(const cv::Mat& rgb, const std::string& what) {
  const cv::Mat back = round_trip(rgb);
  ASSERT_FALSE(back.empty()) << what << ": does not decode";
  ASSERT_EQ(back.size(), rgb.size()) << what;
  EXPECT_EQ(cv::norm(back, rgb, cv::NORM_INF), 0.0) << what;
}

// A frame like the renderer's: flat sky and road, a gradient, a noisy band, sharp edges.
cv::Mat scene_like(int width, int height) {
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(180, 200, 230));
  cv::rectangle(img, {0, height / 2}, {width, height}, cv::Scalar(90, 90, 95), cv::FILLED);
  for (int x = 0; x < width; ++x)
    cv::line(img, {x, height / 3}, {x, height / 2 - 1}, cv::Scalar(x % 256, 120, 255 - x % 256));
  cv::Mat band = img(cv::Rect(0, 2 * height / 3, width, std::max(1, height / 10)));
  cv::randu(band, 0, 255);
  cv::circle(img, {width / 3, height / 2}, std::max(1, height / 8), cv::Scalar(250, 30, 30),
             cv::FILLED);
  return img;
}

TEST(PngEncoder, ImagesOfEveryKindDecodeToExactlyWhatWasEncoded) {
  expect_lossless(cv::Mat(180, 300, CV_8UC3, cv::Scalar(10, 20, 30)), "flat 300x180");
  expect_lossless(scene_like(300, 180), "scene 300x180");
  cv::Mat noise(180, 300, CV_8UC3);
  cv::randu(noise, 0, 256);
  expect_lossless(noise, "noise 300x180");
  expect_lossless(cv::Mat(1, 1, CV_8UC3, cv::Scalar(1, 2, 3)), "1x1");
  expect_lossless(scene_like(7, 3), "7x3");
  expect_lossless(scene_like(1, 200), "1x200 (the row distance equals the pixel distance)");
  // Rows longer than deflate's 32 KB window: the row-up distance is out of reach.
  expect_lossless(scene_like(12000, 4), "12000x4");
  // Long runs: matches of the longest length (258) back to back.
  cv::Mat stripes(64, 1000, CV_8UC3, cv::Scalar(0, 0, 0));
  for (int y = 0; y < 64; y += 2) stripes.row(y).setTo(cv::Scalar(255, 128, 1));
  expect_lossless(stripes, "stripes 1000x64");
}

TEST(PngEncoder, RenderedLookingFramesCompress) {
  std::size_t bytes = 0;
  ASSERT_FALSE(round_trip(scene_like(300, 180), &bytes).empty());
  EXPECT_LT(bytes, 300u * 180 * 3 / 4);
}

TEST(PngEncoder, EveryLevelIsLosslessAndHigherLevelsAreNotLarger) {
  const cv::Mat img = scene_like(300, 180);
  const std::span<const std::uint8_t> rgb(img.data, img.total() * 3);
  std::vector<std::size_t> sizes;
  for (int level = 0; level <= 9; ++level) {
    std::vector<std::uint8_t> file;
    encode_png_rgb(rgb, 300, 180, file, level);
    const cv::Mat bgr = cv::imdecode(file, cv::IMREAD_COLOR);
    ASSERT_FALSE(bgr.empty()) << "level " << level;
    cv::Mat back;
    cv::cvtColor(bgr, back, cv::COLOR_BGR2RGB);
    EXPECT_EQ(cv::norm(back, img, cv::NORM_INF), 0.0) << "level " << level;
    sizes.push_back(file.size());
  }
  EXPECT_GT(sizes[0], 300u * 180 * 3);  // stored
  EXPECT_LE(sizes[9], sizes[1]);
  std::vector<std::uint8_t> file;
  for (int bad : {-1, 10}) {
    try {
      encode_png_rgb(rgb, 300, 180, file, bad);
      ADD_FAILURE() << "level " << bad << " was taken";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kInvalidArg);
      EXPECT_NE(std::string(e.what()).find("0..9"), std::string::npos) << e.what();
    }
  }
}

TEST(PngEncoder, WrittenFilesAreWholePngsAndUnwritableOnesNameThePath) {
  const std::string dir = testing::fresh_dir("png");
  const cv::Mat img = scene_like(40, 24);
  const std::span<const std::uint8_t> rgb(img.data, img.total() * 3);
  write_png_rgb(dir + "/a.png", rgb, 40, 24);
  EXPECT_EQ(check_png_file(dir + "/a.png"), "");
  cv::Mat back = cv::imread(dir + "/a.png", cv::IMREAD_COLOR);
  ASSERT_FALSE(back.empty());
  cv::cvtColor(back, back, cv::COLOR_BGR2RGB);
  EXPECT_EQ(cv::norm(back, img, cv::NORM_INF), 0.0);
  try {
    write_png_rgb(dir + "/no/such/folder/b.png", rgb, 40, 24);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kIo);
    EXPECT_NE(std::string(e.what()).find("/no/such/folder/b.png: cannot write the PNG"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(write_png_rgb(dir + "/c.png", rgb, 41, 24), Error);  // wrong buffer size
}

}  // namespace
}  // namespace e2e::data
