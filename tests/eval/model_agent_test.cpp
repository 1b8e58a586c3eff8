// ModelAgent and make_agent: a checkpoint drives a benchmark run from the centre camera,
// deterministically; models that do not fit the camera and bad checkpoint paths are refused
// with messages naming the problem; the video shows the camera beside the top-down view.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>

#include <opencv2/videoio.hpp>

#include "core/base/error.hpp"
#include "core/eval/driving_agent.hpp"
#include "core/eval/model_agent.hpp"
#include "core/eval/route_benchmark.hpp"
#include "core/eval/topdown_video.hpp"
#include "core/nn/io/checkpoint.hpp"

namespace e2e::eval {
namespace {

namespace fs = std::filesystem;

std::unique_ptr<nn::Model> untrained(const std::string& spec) {
  nn::ModelOptions o;
  o.seed = 5;
  o.threads = 1;
  return std::make_unique<nn::Model>(nn::resolve_model_spec(spec), o);
}

agents::ModelDriverOptions one_thread() {
  agents::ModelDriverOptions o;
  o.threads = 1;
  return o;
}

BenchmarkConfig short_run(double seconds) {
  BenchmarkConfig c;
  c.town = "town2";
  c.runs = 1;
  c.vehicles = 0;
  c.time_limit_s = seconds;
  return c;
}

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("e2e_eval_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

ErrorCode code_of(const std::function<void()>& fn, std::string* message = nullptr) {
  try {
    fn();
  } catch (const Error& e) {
    if (message) *message = e.what();
    return e.code();
  }
  return ErrorCode::kInternal;  // nothing thrown
}

TEST(ModelAgent, RefusesAModelThatDoesNotFitTheCamera) {
  const char* spec = R"(model small
image 12x16x3
input measurements 3
input hlc 4
crop top=2
normalise
conv 4 3x3 stride=2 relu
flatten
concat measurements hlc
dense 3
output steer throttle brake
)";
  std::string message;
  EXPECT_EQ(code_of([&] { ModelAgent agent(agents::ModelDriver(untrained(spec))); }, &message),
            ErrorCode::kInvalidArg);
  EXPECT_NE(message.find("12x16x3"), std::string::npos) << message;
  EXPECT_NE(message.find("180x300x3"), std::string::npos) << message;
}

TEST(ModelAgent, DrivesARunFromTheCentreCameraDeterministically) {
  const BenchmarkConfig config = short_run(1.0);
  ModelAgent a(agents::ModelDriver(untrained("cnn_lstm"), one_thread()));
  EXPECT_EQ(a.camera().rgb, nullptr);
  EXPECT_EQ(a.camera().width, 300);
  EXPECT_EQ(a.camera().height, 180);
  const BenchmarkResult first = run_route_benchmark(config, a);
  ASSERT_EQ(first.runs.size(), 1u);
  EXPECT_EQ(first.runs[0].steps, 20u);
  EXPECT_EQ(first.runs[0].status, world::EpisodeStatus::kTimeLimit);
  ASSERT_NE(a.camera().rgb, nullptr);
  // A rendered view: not one colour.
  const std::uint8_t* rgb = a.camera().rgb;
  bool varied = false;
  for (int i = 3; i < 300 * 180 * 3 && !varied; i += 3) varied = rgb[i] != rgb[0];
  EXPECT_TRUE(varied);

  ModelAgent b(agents::ModelDriver(untrained("cnn_lstm"), one_thread()));
  const BenchmarkResult second = run_route_benchmark(config, b);
  EXPECT_EQ(second.runs[0].trajectory, first.runs[0].trajectory);
  EXPECT_EQ(second.runs[0].route_completion, first.runs[0].route_completion);
  EXPECT_EQ(b.driver().last_prediction(), a.driver().last_prediction());
}

TEST(MakeAgent, KnowsTheAutopilotAndCheckpoints) {
  EXPECT_NE(make_agent("autopilot"), nullptr);
  const fs::path dir = temp_dir("make_agent");
  const fs::path checkpoint = dir / "best.e2e";
  nn::save_checkpoint(*untrained("cnn"), checkpoint.string());
  EXPECT_TRUE(is_checkpoint_agent(checkpoint.string()));
  auto agent = make_agent(checkpoint.string(), one_thread());
  ASSERT_NE(dynamic_cast<ModelAgent*>(agent.get()), nullptr);
  // Any existing file is taken for a checkpoint, whatever its name.
  const fs::path renamed = dir / "model.bin";
  fs::copy_file(checkpoint, renamed);
  EXPECT_NE(dynamic_cast<ModelAgent*>(make_agent(renamed.string(), one_thread()).get()), nullptr);

  std::string message;
  EXPECT_EQ(code_of([&] { make_agent("human"); }, &message), ErrorCode::kInvalidArg);
  EXPECT_NE(message.find("'autopilot'"), std::string::npos) << message;
  const std::string missing = (dir / "missing.e2e").string();
  EXPECT_EQ(code_of([&] { make_agent(missing); }, &message), ErrorCode::kIo);
  EXPECT_NE(message.find(missing), std::string::npos) << message;
  const fs::path garbage = dir / "garbage.e2e";
  std::ofstream(garbage) << "not a model";
  EXPECT_EQ(code_of([&] { make_agent(garbage.string()); }, &message), ErrorCode::kFormat);
  EXPECT_NE(message.find(garbage.string()), std::string::npos) << message;
  fs::remove_all(dir);
}

TEST(TopdownVideo, ShowsAModelAgentsCameraBesideTheMap) {
  const fs::path dir = temp_dir("video");
  const std::string path = (dir / "run.mp4").string();
  ModelAgent agent(agents::ModelDriver(untrained("cnn"), one_thread()));
  TopdownVideoOptions options;
  options.pixels_per_m = 1.0;
  options.frame_every = 2;
  int frames = 0;
  {
    TopdownVideo video(path, options, &agent);
    run_route_benchmark(short_run(1.0), agent, {}, &video);
    frames = video.frames();
  }
  EXPECT_EQ(frames, 11);  // the start and every second of 20 steps
  cv::VideoCapture cap(path);
  ASSERT_TRUE(cap.isOpened());
  const int width = static_cast<int>(cap.get(cv::CAP_PROP_FRAME_WIDTH));
  const int height = static_cast<int>(cap.get(cv::CAP_PROP_FRAME_HEIGHT));
  // The camera at the map's height, 300:180, beside the map.
  EXPECT_GT(width, height + height * 5 / 3 - 4);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace e2e::eval
