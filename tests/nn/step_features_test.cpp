// Model::step_features + predict_from_step_features: the split a driver uses to run the per-step
// layers once per camera frame must give what predict() gives on the whole sequence.
#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "core/base/error.hpp"
#include "core/nn/model/model.hpp"
#include "tests/nn/allocation_counter.hpp"
#include "tests/nn/model_test_support.hpp"
#include "tests/nn/tiny_models.hpp"

namespace e2e::nn {
namespace {

using testing::Inputs;
using testing::make_inputs;

ModelOptions options(int threads) {
  ModelOptions o;
  o.seed = 7;
  o.threads = threads;
  return o;
}

std::size_t step_image_bytes(const Model& m) {
  return m.image_bytes_per_sample() / static_cast<std::size_t>(m.spec().sequence);
}

// Sample `sample` of `in` through the split: each step's features, then the head.
std::vector<float> split_predict(Model& m, const Inputs& in, int sample) {
  const int steps = m.spec().sequence;
  const std::size_t image = step_image_bytes(m);
  const std::size_t per_step = static_cast<std::size_t>(m.spec().features_per_step());
  std::vector<float> features(steps * m.step_feature_size());
  for (int t = 0; t < steps; ++t) {
    const std::size_t row = static_cast<std::size_t>(sample) * steps + t;
    m.step_features(in.images.data() + row * image, image, in.features.data() + row * per_step,
                    per_step, features.data() + t * m.step_feature_size(), m.step_feature_size());
  }
  std::vector<float> out(m.outputs());
  m.predict_from_step_features(features.data(), features.size(), out.data(), out.size());
  return out;
}

void expect_split_equals_predict(const std::string& spec, int threads) {
  Model m(resolve_model_spec(spec), options(threads));
  const Inputs in = make_inputs(m, 3, 11);
  std::vector<float> whole(3 * m.outputs());
  m.predict(in.view(), whole.data(), whole.size());
  for (int s = 0; s < 3; ++s) {
    const std::vector<float> split = split_predict(m, in, s);
    for (int k = 0; k < m.outputs(); ++k)
      EXPECT_NEAR(split[k], whole[s * m.outputs() + k], 1e-5)
          << m.spec().name << " threads " << threads << " sample " << s << " output " << k;
  }
}

TEST(StepFeatures, SplitEqualsPredict) {
  for (int threads : {1, 2}) {
    expect_split_equals_predict(testing::kTinyCnn, threads);
    expect_split_equals_predict(testing::kTinyLstm, threads);
  }
}

// The paper's CNN-LSTM at full size (180 x 300 images; skipped under the sanitizers).
TEST(StepFeatures, SlowSplitEqualsPredictForThePapersCnnLstm) {
  for (int threads : {1, 2}) expect_split_equals_predict("cnn_lstm", threads);
}

TEST(StepFeatures, FeatureSizeIsTheOutputOfTheLayersBeforeTheLstm) {
  Model lstm(resolve_model_spec("cnn_lstm"), options(1));
  EXPECT_EQ(lstm.step_feature_size(), 100u);  // dense 100 feeds the lstm
  Model cnn(resolve_model_spec("cnn"), options(1));
  EXPECT_EQ(cnn.step_feature_size(), 3u);  // no lstm: the whole model is per step
}

TEST(StepFeatures, FollowsTrainedWeights) {
  // The lstm packs its weights: a training step must reach the split path as well.
  Model m(resolve_model_spec(testing::kTinyLstm), options(2));
  const Inputs in = make_inputs(m, 2, 5);
  const std::vector<float> before = split_predict(m, in, 0);
  const std::vector<float> targets(2 * m.outputs(), 0.7f);
  for (int i = 0; i < 3; ++i) m.train_step(in.view(), targets.data(), targets.size());
  std::vector<float> whole(2 * m.outputs());
  m.predict(in.view(), whole.data(), whole.size());
  const std::vector<float> after = split_predict(m, in, 0);
  bool changed = false;
  for (int k = 0; k < m.outputs(); ++k) {
    EXPECT_NEAR(after[k], whole[k], 1e-5);
    changed = changed || after[k] != before[k];
  }
  EXPECT_TRUE(changed);
}

TEST(StepFeatures, AllocateNothingOnceWarm) {
  for (const std::string& spec : {testing::kTinyLstm, testing::kTinyCnn}) {
    Model m(resolve_model_spec(spec), options(2));
    const Inputs in = make_inputs(m, 1, 3);
    split_predict(m, in, 0);  // lays out the arena
    const int steps = m.spec().sequence;
    const std::size_t per_step = static_cast<std::size_t>(m.spec().features_per_step());
    std::vector<float> features(steps * m.step_feature_size()), out(m.outputs());
    testing::AllocationCounter count;
    for (int t = 0; t < steps; ++t)
      m.step_features(in.images.data(), step_image_bytes(m), in.features.data(), per_step,
                      features.data() + t * m.step_feature_size(), m.step_feature_size());
    m.predict_from_step_features(features.data(), features.size(), out.data(), out.size());
    EXPECT_EQ(count.allocations(), 0u) << spec;
  }
}

TEST(StepFeatures, WrongSizesAreRefused) {
  Model m(resolve_model_spec(testing::kTinyLstm), options(1));
  const Inputs in = make_inputs(m, 1, 3);
  const std::size_t image = step_image_bytes(m);
  std::vector<float> f(m.step_feature_size()), out(m.outputs());
  const auto code = [](const auto& fn) {
    try {
      fn();
    } catch (const Error& e) {
      return e.code();
    }
    return ErrorCode::kInternal;  // nothing thrown
  };
  EXPECT_EQ(code([&] {
              m.step_features(in.images.data(), image - 1, in.features.data(), 7, f.data(),
                              f.size());
            }),
            ErrorCode::kInvalidArg);
  EXPECT_EQ(code([&] {
              m.step_features(in.images.data(), image, in.features.data(), 6, f.data(), f.size());
            }),
            ErrorCode::kInvalidArg);
  EXPECT_EQ(code([&] {
              m.step_features(in.images.data(), image, in.features.data(), 7, f.data(),
                              f.size() - 1);
            }),
            ErrorCode::kBufferTooSmall);
  std::vector<float> bad(in.features.begin(), in.features.begin() + 7);
  bad[2] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(
      code([&] { m.step_features(in.images.data(), image, bad.data(), 7, f.data(), f.size()); }),
      ErrorCode::kInvalidArg);
  std::vector<float> seq(m.spec().sequence * m.step_feature_size());
  EXPECT_EQ(code([&] {
              m.predict_from_step_features(seq.data(), seq.size() - 1, out.data(), out.size());
            }),
            ErrorCode::kInvalidArg);
  EXPECT_EQ(code([&] { m.predict_from_step_features(seq.data(), seq.size(), out.data(), 2); }),
            ErrorCode::kBufferTooSmall);
}

}  // namespace
}  // namespace e2e::nn
