#pragma once
// A top-down mp4 (OpenCV, mp4v) of one benchmark run: the ego, the traffic, the lights and the
// route, a frame every `frame_every` control steps played at `fps`: by default every 4th step of
// 0.05 s at 20 fps, 4x faster than real time, so a 10-minute route is a 2.5-minute video. Given an
// agent with a camera (a model agent), each frame shows the camera image the agent last drove
// from to the right of the top-down view, scaled to its height (black before the first step).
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
  // the path if it cannot be written). `camera_of`, when given, must outlive the video.
  TopdownVideo(std::string path, TopdownVideoOptions options = {},
               const DrivingAgent* camera_of = nullptr);

  void begin(const world::World& world, int run) override;
  void frame(const world::World& world, int run) override;
  void end(const world::World& world, int run) override;
  int frames() const { return frames_; }

 private:
  void write_frame(const world::World& world);

  std::string path_;
  TopdownVideoOptions options_;
  const DrivingAgent* camera_of_ = nullptr;
  cv::Size camera_size_;  // of the camera panel in the video; empty without a camera
  cv::Mat camera_bgr_, frame_;
  std::unique_ptr<TopdownView> view_;
  cv::VideoWriter writer_;
  cv::Mat image_;
  int frames_ = 0;
};

}  // namespace e2e::eval
