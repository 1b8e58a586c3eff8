// Shared frames (issue 12): a CNN-LSTM batch whose overlapping windows share their frames runs
// each distinct frame through the per-step layers once and adds the gradients of the steps that
// share it; losses, gradients and trained weights equal those of the batch with every step's frame
// copied out.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/base/error.hpp"
#include "core/nn/model/model.hpp"
#include "tests/nn/tiny_models.hpp"

namespace e2e::nn {
namespace {

constexpr int kSamples = 4, kSteps = 3, kFrames = 6, kPerStep = 7;

struct Shared {
  std::vector<std::uint8_t> frames;
  std::vector<float> frame_features;
  std::vector<std::int32_t> frame_of;
  std::vector<float> targets;
  // The same batch with every step's frame copied out.
  std::vector<std::uint8_t> images;
  std::vector<float> features;
};

Shared make_batch(const Model& m) {
  Shared s;
  const std::size_t bytes = m.image_bytes_per_sample() / kSteps;
  s.frames.resize(kFrames * bytes);
  for (std::size_t i = 0; i < s.frames.size(); ++i)
    s.frames[i] = static_cast<std::uint8_t>((i * 37 + i / bytes * 11) & 0xFF);
  s.frame_features.resize(kFrames * kPerStep);
  for (std::size_t i = 0; i < s.frame_features.size(); ++i)
    s.frame_features[i] = static_cast<float>(std::sin(0.7 * static_cast<double>(i)));
  // Sample i sees frames i, i+1, i+2 (windows one step apart); frame 5 is sample 3's last.
  for (int i = 0; i < kSamples; ++i)
    for (int k = 0; k < kSteps; ++k) s.frame_of.push_back(i + k);
  for (int i = 0; i < kSamples * 3; ++i) s.targets.push_back(0.1f * static_cast<float>(i % 5));
  for (std::int32_t f : s.frame_of) {
    s.images.insert(s.images.end(), s.frames.begin() + f * bytes,
                    s.frames.begin() + (f + 1) * bytes);
    s.features.insert(s.features.end(), s.frame_features.begin() + f * kPerStep,
                      s.frame_features.begin() + (f + 1) * kPerStep);
  }
  return s;
}

SharedBatchView shared_view(const Shared& s) {
  SharedBatchView v;
  v.samples = kSamples;
  v.frames = kFrames;
  v.images = s.frames.data();
  v.image_bytes = s.frames.size();
  v.features = s.frame_features.data();
  v.feature_count = s.frame_features.size();
  v.frame_of = s.frame_of.data();
  v.frame_of_count = s.frame_of.size();
  return v;
}

BatchView plain_view(const Shared& s) {
  BatchView v;
  v.samples = kSamples;
  v.images = s.images.data();
  v.image_bytes = s.images.size();
  v.features = s.features.data();
  v.feature_count = s.features.size();
  return v;
}

ModelOptions options() {
  ModelOptions o;
  o.seed = 9;
  o.threads = 2;
  return o;
}

TEST(SharedFrames, GradientsEqualThoseOfTheCopiedOutBatch) {
  Model shared(resolve_model_spec(testing::kTinyLstm), options());
  Model plain(resolve_model_spec(testing::kTinyLstm), options());
  const Shared s = make_batch(shared);
  const double a = shared.compute_gradients(shared_view(s), s.targets.data(), s.targets.size());
  const double b = plain.compute_gradients(plain_view(s), s.targets.data(), s.targets.size());
  EXPECT_NEAR(a, b, 1e-6 * std::max(1.0, std::abs(b)));
  double scale = 0;
  for (std::size_t i = 0; i < plain.parameters().count(); ++i)
    scale = std::max(scale, static_cast<double>(std::abs(plain.parameters().grads()[i])));
  ASSERT_GT(scale, 0);
  for (std::size_t i = 0; i < plain.parameters().count(); ++i)
    ASSERT_NEAR(shared.parameters().grads()[i], plain.parameters().grads()[i], 1e-5 * scale) << i;
}

TEST(SharedFrames, TrainingStepsGiveTheSameWeightsAndLosses) {
  Model shared(resolve_model_spec(testing::kTinyLstm), options());
  Model plain(resolve_model_spec(testing::kTinyLstm), options());
  const Shared s = make_batch(shared);
  for (int step = 0; step < 5; ++step) {
    shared.train_step(shared_view(s), s.targets.data(), s.targets.size());
    plain.train_step(plain_view(s), s.targets.data(), s.targets.size());
  }
  for (std::size_t i = 0; i < plain.parameters().count(); ++i)
    ASSERT_NEAR(shared.parameters().values()[i], plain.parameters().values()[i], 1e-5) << i;
  EXPECT_NEAR(shared.evaluate_loss(shared_view(s), s.targets.data(), s.targets.size()),
              plain.evaluate_loss(plain_view(s), s.targets.data(), s.targets.size()), 1e-6);
}

TEST(SharedFrames, BadViewsAreRefused) {
  Model lstm(resolve_model_spec(testing::kTinyLstm), options());
  const Shared s = make_batch(lstm);
  auto expect_refused = [&](SharedBatchView v, const char* part) {
    try {
      lstm.compute_gradients(v, s.targets.data(), s.targets.size());
      FAIL() << part;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kInvalidArg);
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  SharedBatchView v = shared_view(s);
  std::vector<std::int32_t> out_of_range = s.frame_of;
  out_of_range[3] = kFrames;
  v.frame_of = out_of_range.data();
  expect_refused(v, "frame_of[3]");
  v = shared_view(s);
  v.frame_of_count -= 1;
  expect_refused(v, "frame_of has");
  v = shared_view(s);
  v.image_bytes -= 1;
  expect_refused(v, "images has");
  Model cnn(resolve_model_spec(testing::kTinyCnn), options());
  try {
    cnn.compute_gradients(shared_view(s), s.targets.data(), s.targets.size());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no sequence layer"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace e2e::nn
