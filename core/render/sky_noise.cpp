#include "core/render/sky_noise.hpp"

#include <cmath>

#include "core/base/seeded_random.hpp"

namespace e2e::render {

std::vector<std::uint8_t> make_sky_noise() {
  constexpr int n = kSkyNoiseSize;
  std::vector<float> sum(static_cast<std::size_t>(n * n), 0.0f);
  SeededRandom random(0xC10D5ull);
  float total = 0;
  // Octaves of lattice noise whose periods divide the image, so it tiles.
  for (int period = 32, octave = 0; period >= 4; period /= 2, ++octave) {
    const int cells = n / period;
    std::vector<float> lattice(static_cast<std::size_t>(cells * cells));
    for (float& v : lattice) v = static_cast<float>(random.unit());
    const float weight = std::pow(0.5f, static_cast<float>(octave));
    total += weight;
    const auto at = [&](int x, int y) {
      return lattice[static_cast<std::size_t>(((y % cells) * cells) + (x % cells))];
    };
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        const float fx = static_cast<float>(x) / static_cast<float>(period);
        const float fy = static_cast<float>(y) / static_cast<float>(period);
        const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
        float tx = fx - static_cast<float>(ix), ty = fy - static_cast<float>(iy);
        tx = tx * tx * (3 - 2 * tx);
        ty = ty * ty * (3 - 2 * ty);
        const float top = at(ix, iy) + (at(ix + 1, iy) - at(ix, iy)) * tx;
        const float bottom = at(ix, iy + 1) + (at(ix + 1, iy + 1) - at(ix, iy + 1)) * tx;
        sum[static_cast<std::size_t>(y * n + x)] += weight * (top + (bottom - top) * ty);
      }
    }
  }
  std::vector<std::uint8_t> out(sum.size());
  for (std::size_t i = 0; i < sum.size(); ++i) {
    out[i] = static_cast<std::uint8_t>(std::lround(255.0f * sum[i] / total));
  }
  return out;
}

}  // namespace e2e::render
