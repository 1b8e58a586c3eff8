#include "core/data/augmentation.hpp"

#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/base/error.hpp"
#include "core/base/seeded_random.hpp"

namespace e2e::data {
namespace {

void brightness(cv::Mat& image, SeededRandom& r) {
  // A shift of up to a fifth of the range either way, like a change of exposure.
  image.convertTo(image, -1, 1.0, r.uniform(-50.0, 50.0));
}

void contrast(cv::Mat& image, SeededRandom& r) {
  const double alpha = r.uniform(0.6, 1.5);
  image.convertTo(image, -1, alpha, 128.0 * (1.0 - alpha));
}

void gaussian_noise(cv::Mat& image, SeededRandom& r) {
  cv::Mat noise(image.size(), CV_16SC3);
  cv::RNG rng(r.next());
  rng.fill(noise, cv::RNG::NORMAL, 0.0, r.uniform(4.0, 16.0));
  cv::Mat wide;
  image.convertTo(wide, CV_16SC3);
  wide += noise;
  wide.convertTo(image, CV_8UC3);
}

void blur(cv::Mat& image, SeededRandom& r) {
  const int k = r.chance(0.5) ? 3 : 5;
  cv::GaussianBlur(image, image, cv::Size(k, k), r.uniform(0.8, 2.0));
}

void dark_polygons(cv::Mat& image, SeededRandom& r) {
  // Shadow-like patches: 1-3 polygons of 3-6 corners, each darkening what lies below it.
  const int count = 1 + static_cast<int>(r.index(3));
  for (int p = 0; p < count; ++p) {
    const double cx = r.uniform(0, image.cols), cy = r.uniform(0, image.rows);
    const double radius = r.uniform(0.1, 0.35) * image.cols;
    const int corners = 3 + static_cast<int>(r.index(4));
    std::vector<cv::Point> poly;
    for (int k = 0; k < corners; ++k) {
      const double angle = (k + r.uniform(-0.3, 0.3)) * 2.0 * CV_PI / corners;
      const double rho = radius * r.uniform(0.5, 1.0);
      poly.emplace_back(static_cast<int>(cx + rho * std::cos(angle)),
                        static_cast<int>(cy + rho * std::sin(angle)));
    }
    cv::Mat mask = cv::Mat::zeros(image.size(), CV_8UC1);
    cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(255));
    cv::Mat darker;
    image.convertTo(darker, -1, r.uniform(0.3, 0.7), 0.0);
    darker.copyTo(image, mask);
  }
}

}  // namespace

std::string_view augmentation_name(Augmentation kind) {
  static constexpr std::array<std::string_view, kAugmentationKinds> kNames{
      "none", "brightness", "contrast", "gaussian_noise", "blur", "dark_polygons"};
  return kNames[static_cast<std::size_t>(kind)];
}

Augmentation augmentation_from_id(int id) {
  if (id < 0 || id >= kAugmentationKinds)
    fail(ErrorCode::kFormat, "augmentation id " + std::to_string(id) + " is not 0..5");
  return static_cast<Augmentation>(id);
}

void apply_augmentation(cv::Mat& image, Augmentation kind, std::uint64_t seed) {
  require(image.type() == CV_8UC3, "augmentation: the image must be 8-bit with 3 channels");
  SeededRandom r(seed);
  switch (kind) {
    case Augmentation::kNone:
      return;
    case Augmentation::kBrightness:
      brightness(image, r);
      return;
    case Augmentation::kContrast:
      contrast(image, r);
      return;
    case Augmentation::kGaussianNoise:
      gaussian_noise(image, r);
      return;
    case Augmentation::kBlur:
      blur(image, r);
      return;
    case Augmentation::kDarkPolygons:
      dark_polygons(image, r);
      return;
  }
}

}  // namespace e2e::data
