#include "core/eval/topdown_video.hpp"

#include <cmath>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "core/base/error.hpp"

namespace e2e::eval {

TopdownVideo::TopdownVideo(std::string path, TopdownVideoOptions options,
                           const DrivingAgent* camera_of)
    : path_(std::move(path)), options_(options), camera_of_(camera_of) {
  require(!path_.empty(), "video: the path is empty");
  require(options_.frame_every >= 1,
          "video: frame_every must be at least 1, got " + std::to_string(options_.frame_every));
  require(options_.run >= 0, "video: run must not be negative");
  require(std::isfinite(options_.fps) && options_.fps > 0, "video: fps must be positive");
}

void TopdownVideo::begin(const world::World& world, int run) {
  if (run != options_.run) return;
  view_ = std::make_unique<TopdownView>(world, options_.pixels_per_m);
  cv::Size size = view_->size();
  camera_size_ = {};
  const CameraFrame camera = camera_of_ ? camera_of_->camera() : CameraFrame{};
  if (camera.width > 0 && camera.height > 0) {
    // The camera at the top-down view's height, width rounded to even for the codec.
    const int h = size.height;
    const int w = 2 * static_cast<int>(std::lround(0.5 * h * camera.width / camera.height));
    camera_size_ = {std::max(2, w), h};
    size.width += camera_size_.width;
  }
  const int fourcc = cv::VideoWriter::fourcc('m', 'p', '4', 'v');
  if (!writer_.open(path_, fourcc, options_.fps, size)) {
    fail(ErrorCode::kIo, "video: cannot write '" + path_ + "' (mp4v at " +
                             std::to_string(size.width) + " x " + std::to_string(size.height) +
                             ")");
  }
  frames_ = 0;
  write_frame(world);
}

// The top-down view, and the camera panel beside it when there is one.
void TopdownVideo::write_frame(const world::World& world) {
  view_->draw(world, image_);
  if (camera_size_.empty()) {
    writer_.write(image_);
  } else {
    const cv::Size top = image_.size();
    frame_.create(top.height, top.width + camera_size_.width, CV_8UC3);
    image_.copyTo(frame_(cv::Rect(0, 0, top.width, top.height)));
    cv::Mat panel = frame_(cv::Rect(top.width, 0, camera_size_.width, camera_size_.height));
    const CameraFrame camera = camera_of_->camera();
    if (camera.rgb == nullptr) {
      panel.setTo(cv::Scalar(0, 0, 0));
    } else {
      const cv::Mat rgb(camera.height, camera.width, CV_8UC3,
                        const_cast<std::uint8_t*>(camera.rgb));
      cv::cvtColor(rgb, camera_bgr_, cv::COLOR_RGB2BGR);
      cv::resize(camera_bgr_, panel, camera_size_, 0, 0, cv::INTER_LINEAR);
    }
    writer_.write(frame_);
  }
  ++frames_;
}

void TopdownVideo::frame(const world::World& world, int run) {
  if (run != options_.run || !writer_.isOpened()) return;
  if (world.measurements().step % static_cast<std::uint64_t>(options_.frame_every) != 0) return;
  write_frame(world);
}

void TopdownVideo::end(const world::World&, int run) {
  if (run != options_.run) return;
  writer_.release();
  view_.reset();
}

}  // namespace e2e::eval
