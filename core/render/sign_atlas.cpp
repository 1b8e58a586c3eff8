#include "core/render/sign_atlas.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

namespace e2e::render {

namespace {

constexpr int kCell = 128;

void draw_face(cv::Mat& atlas, int col, int row, int kmh) {
  const cv::Rect cell(col * kCell, row * kCell, kCell, kCell);
  cv::Mat face = atlas(cell);
  const cv::Scalar red(200, 25, 30, 255), white(245, 245, 245, 255), black(15, 15, 15, 255);
  // Red outside the disc too, so that filtering at the rim blends into the ring, not into white.
  face.setTo(red);
  const cv::Point c(kCell / 2, kCell / 2);
  cv::circle(face, c, kCell * 39 / 100, white, cv::FILLED, cv::LINE_AA);
  const std::string text = std::to_string(kmh);
  const int font = cv::FONT_HERSHEY_DUPLEX;
  const int thickness = kCell / 16;
  int baseline = 0;
  const cv::Size unit = cv::getTextSize(text, font, 1.0, thickness, &baseline);
  const double scale = std::min(0.56 * kCell / unit.width, 0.36 * kCell / unit.height);
  const cv::Size size = cv::getTextSize(text, font, scale, thickness, &baseline);
  cv::putText(face, text, {c.x - size.width / 2, c.y + size.height / 2}, font, scale, black,
              thickness, cv::LINE_AA);
}

}  // namespace

SignAtlas build_sign_atlas(const std::vector<double>& kmh) {
  std::map<int, std::array<float, 4>> cells;
  for (double v : kmh) cells[static_cast<int>(std::lround(v))] = {};
  const int n = std::max<int>(1, static_cast<int>(cells.size()));
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  SignAtlas atlas;
  atlas.width = atlas.height = side * kCell;
  cv::Mat image(atlas.height, atlas.width, CV_8UC4, cv::Scalar(200, 25, 30, 255));
  int i = 0;
  for (auto& [limit, cell] : cells) {
    const int col = i % side, row = i / side;
    draw_face(image, col, row, limit);
    const float inv = 1.0f / static_cast<float>(side);
    cell = {(static_cast<float>(col) + 0.5f) * inv, (static_cast<float>(row) + 0.5f) * inv,
            0.5f * inv, 0.5f * inv};
    ++i;
  }
  atlas.cells = std::move(cells);
  atlas.rgba.assign(image.data, image.data + image.total() * image.elemSize());
  return atlas;
}

}  // namespace e2e::render
