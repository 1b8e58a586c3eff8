#include "core/train/test_loss.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/base/atomic_file.hpp"
#include "core/base/error.hpp"
#include "core/nn/io/checkpoint.hpp"
#include "core/nn/model/model.hpp"
#include "core/train/output_losses.hpp"
#include "core/train/split_pass.hpp"
#include "tests/train/train_fixture.hpp"

namespace e2e::train {
namespace {

using data::testing::fresh_dir;
using testing::kSetCnn;
using testing::kSetLstm;
using testing::tiny_set;

std::string saved_model(const std::string& spec) {
  nn::ModelOptions o;
  o.threads = 1;
  nn::Model m(nn::resolve_model_spec(spec), o);
  const std::string path = fresh_dir("model") + "/m.e2e";
  nn::save_checkpoint(m, path);
  return path;
}

TEST(OutputLosses, MeanSquaredErrorPerOutputAndTheirMean) {
  OutputLosses l(2);
  const float p1[] = {1, 2}, t1[] = {0, 0};
  const float p2[] = {3, 2, 0, 0}, t2[] = {0, 0, 0, 4};
  l.add(p1, t1, 1);
  OutputLosses more(2);
  more.add(p2, t2, 2);
  l.merge(more);
  EXPECT_EQ(l.items(), 3);
  EXPECT_DOUBLE_EQ(l.per_output()[0], (1.0 + 9.0 + 0.0) / 3);
  EXPECT_DOUBLE_EQ(l.per_output()[1], (4.0 + 4.0 + 16.0) / 3);
  EXPECT_DOUBLE_EQ(l.total(), (10.0 / 3 + 24.0 / 3) / 2);
}

TEST(TestLoss, AllIsTheItemWeightedUnionOfTheSplits) {
  const std::string model = saved_model(kSetCnn);
  TestLossOptions o;
  o.threads = 1;
  o.batch_size = 7;
  const TestLossResult all = test_loss(model, tiny_set(), o);
  o.split = "train";
  const TestLossResult train = test_loss(model, tiny_set(), o);
  o.split = "val";
  const TestLossResult val = test_loss(model, tiny_set(), o);
  EXPECT_EQ(all.items, train.items + val.items);
  EXPECT_EQ(all.outputs, (std::vector<std::string>{"steer", "throttle", "brake"}));
  ASSERT_EQ(all.per_output.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_NEAR(all.per_output[k],
                (train.per_output[k] * train.items + val.per_output[k] * val.items) / all.items,
                1e-9);
  EXPECT_NEAR(all.loss, (all.per_output[0] + all.per_output[1] + all.per_output[2]) / 3, 1e-12);
  EXPECT_GT(all.loss, 0);
  EXPECT_EQ(all.split, "all");
}

TEST(TestLoss, SequenceModelsAreScoredOnSequences) {
  const auto set = data::load_training_set(tiny_set());
  TestLossOptions o;
  o.threads = 1;
  const TestLossResult r = test_loss(saved_model(kSetLstm), tiny_set(), o);
  EXPECT_EQ(r.items, static_cast<std::int64_t>(set->sequences.size()));
}

TEST(TestLoss, CancelAndBadInput) {
  const std::string model = saved_model(kSetCnn);
  TestLossOptions o;
  o.threads = 1;
  o.batch_size = 4;
  try {
    test_loss(model, tiny_set(), o, [](const Progress& p) { return p.done < 2; });
    ADD_FAILURE() << "not cancelled";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kBadState);
  }
  auto code_of = [&](const std::string& checkpoint, const std::string& set,
                     const TestLossOptions& opts) {
    try {
      test_loss(checkpoint, set, opts);
    } catch (const Error& e) {
      return e.code();
    }
    return ErrorCode::kInternal;
  };
  EXPECT_EQ(code_of(model + ".missing", tiny_set(), o), ErrorCode::kIo);
  const std::string corrupt = fresh_dir("bad") + "/m.e2e";
  write_file_atomic(corrupt, "E2EMODEL and then nonsense");
  EXPECT_EQ(code_of(corrupt, tiny_set(), o), ErrorCode::kFormat);
  EXPECT_EQ(code_of(model, fresh_dir("noset"), o), ErrorCode::kIo);
  TestLossOptions bad = o;
  bad.split = "test";
  EXPECT_EQ(code_of(model, tiny_set(), bad), ErrorCode::kInvalidArg);
  bad = o;
  bad.batch_size = 0;
  EXPECT_EQ(code_of(model, tiny_set(), bad), ErrorCode::kInvalidArg);
}

}  // namespace
}  // namespace e2e::train

namespace e2e::train {
namespace {

// Validation on shared frames: each frame through the convolutions once, augmented windows on
// their own, so the pass sees exactly the plain pass's inputs.
TEST(SplitPass, SharedFramesGiveThePlainPassLoss) {
  nn::ModelOptions o;
  o.threads = 2;
  nn::Model m(nn::resolve_model_spec(testing::kSetLstm), o);
  const std::shared_ptr<const data::TrainingSet> set = data::load_training_set(testing::tiny_set());
  SplitPassOptions po;
  po.batch_size = 8;
  // The convolution's work (the model's profile) says how many frames each pass ran.
  const auto conv_flops = [&] { return m.layer_profile()[1].forward_flops; };
  m.set_profiling(true);
  const OutputLosses plain = evaluate_split(m, set, po, {});
  const double plain_flops = conv_flops();
  m.set_profiling(true);
  po.shared_frames = true;
  const OutputLosses shared = evaluate_split(m, set, po, {});
  EXPECT_LT(conv_flops(), 0.8 * plain_flops);
  ASSERT_GT(plain.items(), 8);
  EXPECT_EQ(shared.items(), plain.items());
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(shared.per_output()[k], plain.per_output()[k], 1e-5 * plain.per_output()[k] + 1e-9)
        << k;
}

// Validation as training draws it: a run's augmented windows take its first window's
// augmentation and share frames, so the pass runs fewer frames than the exact one, over the same
// windows, and gives the same loss every time (an unshuffled, fixed draw).
TEST(SplitPass, RunAugmentationSharesTheAugmentedWindowsFramesToo) {
  nn::ModelOptions o;
  o.threads = 2;
  nn::Model m(nn::resolve_model_spec(testing::kSetLstm), o);
  const std::shared_ptr<const data::TrainingSet> set = data::load_training_set(testing::tiny_set());
  SplitPassOptions po;
  po.batch_size = 8;
  po.shared_frames = true;
  const auto conv_flops = [&] { return m.layer_profile()[1].forward_flops; };
  m.set_profiling(true);
  const OutputLosses exact = evaluate_split(m, set, po, {});
  const double exact_flops = conv_flops();
  po.exact_augmentation = false;
  m.set_profiling(true);
  const OutputLosses runs = evaluate_split(m, set, po, {});
  EXPECT_LT(conv_flops(), 0.8 * exact_flops);
  const OutputLosses again = evaluate_split(m, set, po, {});
  EXPECT_EQ(runs.items(), exact.items());
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(std::isfinite(runs.per_output()[k])) << k;
    EXPECT_EQ(again.per_output()[k], runs.per_output()[k]) << k;
  }
}

}  // namespace
}  // namespace e2e::train
