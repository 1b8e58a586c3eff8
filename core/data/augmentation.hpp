#pragma once
// The paper's image augmentations (section 4.2): a random change of brightness or contrast,
// Gaussian noise, blur, or random dark polygons. A training set stores only the transform's id and
// seed per sample; the reader applies it when it decodes the image, so the set holds no copies and
// the same (id, seed) always gives the same image.
#include <cstdint>
#include <opencv2/core.hpp>
#include <string_view>

namespace e2e::data {

enum class Augmentation : int {
  kNone = 0,
  kBrightness = 1,
  kContrast = 2,
  kGaussianNoise = 3,
  kBlur = 4,
  kDarkPolygons = 5,
};
inline constexpr int kAugmentationKinds = 6;

std::string_view augmentation_name(Augmentation kind);
// Error(kFormat) for an id outside 0..5.
Augmentation augmentation_from_id(int id);

// Transforms an 8-bit 3-channel image in place; deterministic in (kind, seed).
void apply_augmentation(cv::Mat& image, Augmentation kind, std::uint64_t seed);

}  // namespace e2e::data
