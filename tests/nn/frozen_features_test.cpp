// A frozen feature extractor: training steps leave the convolutional weights (and their Adam
// moments) exactly as they were while the head trains as it would; the head's gradients are the
// unfrozen model's; unfreezing trains everything again; the shared-frames path freezes the same.
#include <gtest/gtest.h>

#include <vector>

#include "core/nn/model/model.hpp"
#include "tests/nn/model_test_support.hpp"
#include "tests/nn/tiny_models.hpp"

namespace e2e::nn {
namespace {

using testing::make_inputs;
using testing::values_of;

ModelOptions options() {
  ModelOptions o;
  o.seed = 4;
  o.threads = 2;
  return o;
}

std::vector<float> targets(int samples) {
  std::vector<float> t;
  for (int i = 0; i < samples * 3; ++i) t.push_back(0.05f * static_cast<float>(i % 7));
  return t;
}

// The flat parameters' first index after the feature extractor's.
std::size_t head_begin(const Model& m) {
  std::size_t end = 0;
  for (const ParameterInfo& p : m.parameters().infos())
    if (p.name.rfind("conv", 0) == 0) end = std::max(end, p.offset + p.size);
  return end;
}

TEST(FrozenFeatures, TheFeatureExtractorIsTheLayersBeforeTheVectorInputs) {
  Model cnn(resolve_model_spec(testing::kTinyCnn), options());
  ASSERT_LT(cnn.feature_layers(), cnn.layers().size());
  EXPECT_EQ(cnn.layers()[cnn.feature_layers()]->name().rfind("concat", 0), 0u);
  Model lstm(resolve_model_spec(testing::kTinyLstm), options());
  EXPECT_EQ(lstm.layers()[lstm.feature_layers()]->name().rfind("concat", 0), 0u);
  EXPECT_FALSE(cnn.features_frozen());
}

TEST(FrozenFeatures, StepsLeaveTheExtractorAndTrainTheHead) {
  Model m(resolve_model_spec(testing::kTinyCnn), options());
  Model free(resolve_model_spec(testing::kTinyCnn), options());
  m.set_features_frozen(true);
  const auto in = make_inputs(m, 6, 3);
  const std::vector<float> t = targets(6);
  const std::vector<float> before = values_of(m);
  const std::size_t head = head_begin(m);
  ASSERT_GT(head, 0u);
  // The first step's head gradients are the unfrozen model's: the head sees the same features.
  m.compute_gradients(in.view(), t.data(), t.size());
  free.compute_gradients(in.view(), t.data(), t.size());
  for (std::size_t i = 0; i < head; ++i) ASSERT_EQ(m.parameters().grads()[i], 0.0f) << i;
  for (std::size_t i = head; i < m.parameters().count(); ++i)
    ASSERT_EQ(m.parameters().grads()[i], free.parameters().grads()[i]) << i;
  for (int s = 0; s < 5; ++s) m.train_step(in.view(), t.data(), t.size());
  const std::vector<float> after = values_of(m);
  for (std::size_t i = 0; i < head; ++i) ASSERT_EQ(after[i], before[i]) << "frozen weight " << i;
  for (std::size_t i = 0; i < head; ++i) ASSERT_EQ(m.optimizer().first_moment()[i], 0.0f) << i;
  bool head_moved = false;
  for (std::size_t i = head; i < after.size() && !head_moved; ++i)
    head_moved = after[i] != before[i];
  EXPECT_TRUE(head_moved);
  // Unfrozen, the extractor trains again.
  m.set_features_frozen(false);
  m.train_step(in.view(), t.data(), t.size());
  const std::vector<float> thawed = values_of(m);
  bool conv_moved = false;
  for (std::size_t i = 0; i < head && !conv_moved; ++i) conv_moved = thawed[i] != after[i];
  EXPECT_TRUE(conv_moved);
}

TEST(FrozenFeatures, ASequenceModelFreezesTheSameOnSharedFrames) {
  Model m(resolve_model_spec(testing::kTinyLstm), options());
  m.set_features_frozen(true);
  const std::size_t head = head_begin(m);
  const std::vector<float> before = values_of(m);
  // Four windows of three steps over six frames, one step apart.
  const int samples = 4, steps = 3, frames = 6;
  const auto in = make_inputs(m, 2, 8);  // 2 samples x 3 steps = 6 frames' bytes and features
  std::vector<std::int32_t> frame_of;
  for (int i = 0; i < samples; ++i)
    for (int k = 0; k < steps; ++k) frame_of.push_back(std::min(frames - 1, i + k));
  SharedBatchView v;
  v.samples = samples;
  v.frames = frames;
  v.images = in.images.data();
  v.image_bytes = in.images.size();
  v.features = in.features.data();
  v.feature_count = in.features.size();
  v.frame_of = frame_of.data();
  v.frame_of_count = frame_of.size();
  const std::vector<float> t = targets(samples);
  for (int s = 0; s < 4; ++s) m.train_step(v, t.data(), t.size());
  const std::vector<float> after = values_of(m);
  for (std::size_t i = 0; i < head; ++i) ASSERT_EQ(after[i], before[i]) << "frozen weight " << i;
  bool head_moved = false;
  for (std::size_t i = head; i < after.size() && !head_moved; ++i)
    head_moved = after[i] != before[i];
  EXPECT_TRUE(head_moved);
}

}  // namespace
}  // namespace e2e::nn
