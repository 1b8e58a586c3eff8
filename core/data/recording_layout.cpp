#include "core/data/recording_layout.hpp"

#include <array>
#include <cstdio>

namespace e2e::data {

std::string image_file(std::int64_t frame, std::string_view camera) {
  std::array<char, 32> num{};
  std::snprintf(num.data(), num.size(), "%06lld", static_cast<long long>(frame));
  return std::string(kImagesDir) + "/" + num.data() + "_" + std::string(camera) + ".png";
}

}  // namespace e2e::data
