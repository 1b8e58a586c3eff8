#pragma once
// A top-down mp4 (OpenCV, mp4v) of one benchmark run: the ego, the traffic, the lights and the
// route, a frame every `frame_every` control steps played at `fps`: by default every 4th step of
// 0.05 s at 20 fps, 4x faster than real time, so a 10-minute route is a 2.5-minute video.
#include <memory>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "core/eval/route_benchmark.hpp"
#include "core/eval/topdown_view.hpp"

namespace e2e::eval {

struct TopdownVideoOptions {
  int run = 0;  // which run to film
  double pixels_per_m = 2.5;
  int frame_every = 4;
  double fps = 20.0;
};

class TopdownVideo final : public EpisodeObserver {
 public:
  // Error(kInvalidArg) for bad options; the file is opened when the run begins (Error(kIo) naming
  // the path if it cannot be written).
  TopdownVideo(std::string path, TopdownVideoOptions options = {});

  void begin(const world::World& world, int run) override;
  void frame(const world::World& world, int run) override;
  void end(const world::World& world, int run) override;
  int frames() const { return frames_; }

 private:
  std::string path_;
  TopdownVideoOptions options_;
  std::unique_ptr<TopdownView> view_;
  cv::VideoWriter writer_;
  cv::Mat image_;
  int frames_ = 0;
};

}  // namespace e2e::eval
