#include "core/eval/topdown_video.hpp"

#include <cmath>
#include <utility>

#include "core/base/error.hpp"

namespace e2e::eval {

TopdownVideo::TopdownVideo(std::string path, TopdownVideoOptions options)
    : path_(std::move(path)), options_(options) {
  require(!path_.empty(), "video: the path is empty");
  require(options_.frame_every >= 1,
          "video: frame_every must be at least 1, got " + std::to_string(options_.frame_every));
  require(options_.run >= 0, "video: run must not be negative");
  require(std::isfinite(options_.fps) && options_.fps > 0, "video: fps must be positive");
}

void TopdownVideo::begin(const world::World& world, int run) {
  if (run != options_.run) return;
  view_ = std::make_unique<TopdownView>(world, options_.pixels_per_m);
  const int fourcc = cv::VideoWriter::fourcc('m', 'p', '4', 'v');
  if (!writer_.open(path_, fourcc, options_.fps, view_->size())) {
    fail(ErrorCode::kIo, "video: cannot write '" + path_ + "' (mp4v at " +
                             std::to_string(view_->size().width) + " x " +
                             std::to_string(view_->size().height) + ")");
  }
  frames_ = 0;
  view_->draw(world, image_);
  writer_.write(image_);
  ++frames_;
}

void TopdownVideo::frame(const world::World& world, int run) {
  if (run != options_.run || !writer_.isOpened()) return;
  if (world.measurements().step % static_cast<std::uint64_t>(options_.frame_every) != 0) return;
  view_->draw(world, image_);
  writer_.write(image_);
  ++frames_;
}

void TopdownVideo::end(const world::World&, int run) {
  if (run != options_.run) return;
  writer_.release();
  view_.reset();
}

}  // namespace e2e::eval
