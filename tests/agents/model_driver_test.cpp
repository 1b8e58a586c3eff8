// ModelDriver: the ring buffer feeds the frames interval steps apart (oldest first, the oldest
// seen repeated at the start), equals a direct predict on the same frames, and maps the outputs
// to controls with the brake threshold.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "core/agents/model_driver.hpp"
#include "core/base/error.hpp"
#include "core/nn/model/driving_inputs.hpp"
#include "core/nn/model/model.hpp"

namespace e2e::agents {
namespace {

// The CNN-LSTM's layer kinds at a size that runs in microseconds.
const char* const kTinySequenceModel = R"(model tiny_driver
image 12x16x3
input measurements 3
input hlc 4
sequence 5
crop top=2
normalise
conv 4 3x3 stride=2 relu
flatten
concat measurements hlc
dense 8
lstm 6
dense 3
output steer throttle brake
)";

std::unique_ptr<nn::Model> tiny_model(const char* spec = kTinySequenceModel) {
  nn::ModelOptions o;
  o.seed = 3;
  o.threads = 1;
  return std::make_unique<nn::Model>(nn::resolve_model_spec(spec), o);
}

// Frame k: distinct bytes per frame; measurements vary with k, the command cycles.
std::vector<std::uint8_t> frame(std::size_t bytes, int k) {
  std::vector<std::uint8_t> f(bytes);
  for (std::size_t i = 0; i < bytes; ++i) f[i] = static_cast<std::uint8_t>((i * 7 + k * 31) & 0xFF);
  return f;
}

world::Measurements measurements(int k) {
  world::Measurements m;
  m.speed_kmh = 3.0 * k;
  m.speed_limit_kmh = 30;
  m.light = k % 4 == 0 ? world::LightState::kRed : world::LightState::kGreen;
  m.command = static_cast<map::Hlc>(k % 4);
  return m;
}

std::vector<float> step_inputs(int k) {
  const world::Measurements m = measurements(k);
  float meas[nn::kModelMeasurements];
  nn::model_measurements(m.speed_kmh, m.speed_limit_kmh, m.light == world::LightState::kRed, meas);
  std::vector<float> f(nn::kModelFeatures);
  nn::model_features(meas, static_cast<std::int32_t>(m.command), f.data());
  return f;
}

TEST(ModelDriver, RingBufferFeedsFramesIntervalApartOldestFirst) {
  ModelDriver driver(tiny_model());
  EXPECT_EQ(driver.history_steps(), 13);  // (5 - 1) x 3 + 1
  const std::vector<std::vector<std::int64_t>> want{
      {0, 0, 0, 0, 0},    // the first frame repeated
      {0, 0, 0, 0, 1},    // only the newest is itself
      {0, 0, 0, 1, 4},    // frame 4: 3 back is frame 1, further back is frame 0
      {0, 0, 0, 3, 6},    // frame 6
      {0, 3, 6, 9, 12},   // frame 12: the buffer is full
      {1, 4, 7, 10, 13},  // frame 13: slides on
      {8, 11, 14, 17, 20},
  };
  const std::vector<int> at{0, 1, 4, 6, 12, 13, 20};
  std::size_t next = 0;
  for (int k = 0; k <= 20; ++k) {
    driver.drive(frame(driver.frame_bytes(), k), measurements(k));
    if (next < at.size() && k == at[next]) {
      EXPECT_EQ(driver.last_sequence(), want[next]) << "frame " << k;
      ++next;
    }
  }
  driver.reset();
  driver.drive(frame(driver.frame_bytes(), 0), measurements(0));
  EXPECT_EQ(driver.last_sequence(), (std::vector<std::int64_t>{0, 0, 0, 0, 0}));
}

// What a direct predict gives for the five frames (and their inputs) `frames`, oldest first.
std::array<float, 3> direct_predict(nn::Model& model, const std::vector<int>& frames) {
  const std::size_t bytes = model.image_bytes_per_sample() / 5;
  std::vector<std::uint8_t> images;
  std::vector<float> features;
  for (int k : frames) {
    const std::vector<std::uint8_t> f = frame(bytes, k);
    images.insert(images.end(), f.begin(), f.end());
    const std::vector<float> in = step_inputs(k);
    features.insert(features.end(), in.begin(), in.end());
  }
  std::array<float, 3> out{};
  model.predict(nn::BatchView{1, images.data(), images.size(), features.data(), features.size()},
                out.data(), out.size());
  return out;
}

TEST(ModelDriver, EqualsADirectPredictOnTheSameFrames) {
  ModelDriver driver(tiny_model());
  auto reference = tiny_model();  // same seed: the same weights
  for (int k = 0; k <= 14; ++k) {
    driver.drive(frame(driver.frame_bytes(), k), measurements(k));
    std::vector<int> frames;
    for (std::int64_t i : driver.last_sequence()) frames.push_back(static_cast<int>(i));
    if (k == 12) {
      EXPECT_EQ(frames, (std::vector<int>{0, 3, 6, 9, 12}));
    }
    const std::array<float, 3> want = direct_predict(*reference, frames);
    for (int o = 0; o < 3; ++o)
      EXPECT_NEAR(driver.last_prediction()[static_cast<std::size_t>(o)],
                  want[static_cast<std::size_t>(o)], 1e-5)
          << "frame " << k << " output " << o;
  }
}

TEST(ModelDriver, SequenceIntervalOneTakesConsecutiveFrames) {
  ModelDriverOptions o;
  o.sequence_interval = 1;
  ModelDriver driver(tiny_model(), o);
  EXPECT_EQ(driver.history_steps(), 5);
  for (int k = 0; k <= 7; ++k) driver.drive(frame(driver.frame_bytes(), k), measurements(k));
  EXPECT_EQ(driver.last_sequence(), (std::vector<std::int64_t>{3, 4, 5, 6, 7}));
}

TEST(ModelDriver, BrakeThresholdDecidesBetweenBrakeAndThrottle) {
  // Below the threshold: no brake, the throttle as predicted (clamped).
  world::VehicleControl c = ModelDriver::controls_from({-1.5f, 0.7f, 0.39f}, 0.4);
  EXPECT_EQ(c.steer, -1.0);
  EXPECT_NEAR(c.throttle, 0.7, 1e-6);
  EXPECT_EQ(c.brake, 0.0);
  // At the threshold still no brake: only a prediction above it brakes.
  c = ModelDriver::controls_from({0.2f, 1.4f, 0.4f}, 0.4);
  EXPECT_EQ(c.brake, 0.0);
  EXPECT_EQ(c.throttle, 1.0);
  // Above: the predicted brake (clamped) and no throttle.
  c = ModelDriver::controls_from({0.2f, 0.9f, 0.55f}, 0.4);
  EXPECT_NEAR(c.brake, 0.55, 1e-6);
  EXPECT_EQ(c.throttle, 0.0);
  EXPECT_NEAR(c.steer, 0.2, 1e-6);
  c = ModelDriver::controls_from({0.0f, -0.3f, 1.8f}, 0.4);
  EXPECT_EQ(c.brake, 1.0);
  // Negative throttle predictions clamp to 0; another threshold moves the switch.
  c = ModelDriver::controls_from({0.0f, -0.3f, 0.5f}, 0.6);
  EXPECT_EQ(c.brake, 0.0);
  EXPECT_EQ(c.throttle, 0.0);
  EXPECT_THROW(
      ModelDriver::controls_from({std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f}, 0.4),
      Error);
}

TEST(ModelDriver, RefusesBadFramesAndOptions) {
  ModelDriver driver(tiny_model());
  const std::vector<std::uint8_t> small(driver.frame_bytes() - 1);
  try {
    driver.drive(small, measurements(0));
    ADD_FAILURE() << "a short frame was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArg);
    EXPECT_NE(std::string(e.what()).find("12 x 16 x 3"), std::string::npos) << e.what();
  }
  ModelDriverOptions bad;
  bad.sequence_interval = 0;
  EXPECT_THROW(ModelDriver(tiny_model(), bad), Error);
  EXPECT_THROW(ModelDriver::from_checkpoint("/nonexistent/best.e2e"), Error);
}

TEST(ModelDriver, SingleFrameModelUsesTheCurrentFrameOnly) {
  nn::ModelOptions o;
  o.threads = 1;
  ModelDriver driver(std::make_unique<nn::Model>(nn::resolve_model_spec("cnn"), o));
  EXPECT_EQ(driver.history_steps(), 1);
  EXPECT_EQ(driver.frame_bytes(), 180u * 300u * 3u);
  for (int k = 0; k < 3; ++k) driver.drive(frame(driver.frame_bytes(), k), measurements(k));
  EXPECT_EQ(driver.last_sequence(), (std::vector<std::int64_t>{2}));
}

// The first prediction of a fresh driver of the spec's model (fixed weights), the light at the
// given state and distance to its stop line: what the red-light input changes.
std::array<float, 3> first_prediction(const std::string& spec, world::LightState light,
                                      double distance) {
  nn::ModelOptions o;
  o.seed = 3;
  o.threads = 1;
  ModelDriver driver(std::make_unique<nn::Model>(nn::resolve_model_spec(spec), o));
  world::Measurements m = measurements(1);
  m.light = light;
  m.light_distance_m = distance;
  driver.drive(frame(driver.frame_bytes(), 1), m);
  return driver.last_prediction();
}

// The red-light input within the spec's horizon only, as the trainer gave it (model_inputs.hpp).
TEST(ModelDriver, RedLightCountsWithinTheSpecsHorizonOnly) {
  EXPECT_TRUE(nn::red_light_input(true, 30, 0));  // no horizon: any red on the route
  EXPECT_TRUE(nn::red_light_input(true, 11.9, 12));
  EXPECT_FALSE(nn::red_light_input(true, 12.1, 12));
  EXPECT_FALSE(nn::red_light_input(true, -1, 12));  // unknown distance
  EXPECT_FALSE(nn::red_light_input(false, 3, 12));

  const std::string spec = std::string(kTinySequenceModel)
                               .replace(std::string(kTinySequenceModel).find("sequence 5"), 10,
                                        "sequence 5\nred_light_horizon 12");
  auto predict = [&](world::LightState light, double distance) {
    return first_prediction(spec, light, distance);
  };
  const auto none = predict(world::LightState::kNone, -1);
  EXPECT_EQ(predict(world::LightState::kRed, 30), none);    // beyond the horizon: not red
  EXPECT_NE(predict(world::LightState::kRed, 8), none);     // within it: red
  EXPECT_EQ(predict(world::LightState::kYellow, 8), none);  // red only: yellow is not marked
}

// A model trained with light_input not_green is given 1 for a yellow light too (within the
// horizon), the same input as for a red one; green stays 0.
TEST(ModelDriver, NotGreenLightInputMarksYellowAsRed) {
  EXPECT_TRUE(nn::light_marked(nn::kRecordedYellowLight, nn::LightInput::kNotGreen));
  EXPECT_FALSE(nn::light_marked(nn::kRecordedYellowLight, nn::LightInput::kRed));
  EXPECT_TRUE(nn::light_marked(nn::kRecordedRedLight, nn::LightInput::kRed));
  for (int state : {0, 1}) {  // none, green
    EXPECT_FALSE(nn::light_marked(state, nn::LightInput::kNotGreen));
    EXPECT_FALSE(nn::light_marked(state, nn::LightInput::kRed));
  }
  const std::string spec = std::string(kTinySequenceModel)
                               .replace(std::string(kTinySequenceModel).find("sequence 5"), 10,
                                        "sequence 5\nred_light_horizon 12\nlight_input not_green");
  ASSERT_EQ(nn::resolve_model_spec(spec).light_input, nn::LightInput::kNotGreen);
  auto predict = [&](world::LightState light, double distance) {
    return first_prediction(spec, light, distance);
  };
  const auto none = predict(world::LightState::kNone, -1);
  const auto red = predict(world::LightState::kRed, 8);
  EXPECT_NE(red, none);
  EXPECT_EQ(predict(world::LightState::kYellow, 8), red);
  EXPECT_EQ(predict(world::LightState::kYellow, 30), none);  // beyond the horizon
  EXPECT_EQ(predict(world::LightState::kGreen, 8), none);
}

}  // namespace
}  // namespace e2e::agents
