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

// The val split's pass with `po` and the convolution's work in it: the model's profile says how
// many frames the pass ran.
struct ProfiledPass {
  OutputLosses losses;
  double conv_flops;
};
ProfiledPass profiled_pass(nn::Model& m, const SplitPassOptions& po) {
  m.set_profiling(true);
  OutputLosses losses = evaluate_split(m, data::load_training_set(testing::tiny_set()), po, {});
  return {std::move(losses), m.layer_profile()[1].forward_flops};
}

nn::ModelOptions two_threads() {
  nn::ModelOptions o;
  o.threads = 2;
  return o;
}

// Validation on shared frames: each frame through the convolutions once, augmented windows on
// their own, so the pass sees exactly the plain pass's inputs.
TEST(SplitPass, SharedFramesGiveThePlainPassLoss) {
  nn::Model m(nn::resolve_model_spec(testing::kSetLstm), two_threads());
  SplitPassOptions po;
  po.batch_size = 8;
  const ProfiledPass plain = profiled_pass(m, po);
  po.shared_frames = true;
  const ProfiledPass shared = profiled_pass(m, po);
  EXPECT_LT(shared.conv_flops, 0.8 * plain.conv_flops);
  ASSERT_GT(plain.losses.items(), 8);
  EXPECT_EQ(shared.losses.items(), plain.losses.items());
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(shared.losses.per_output()[k], plain.losses.per_output()[k],
                1e-5 * plain.losses.per_output()[k] + 1e-9)
        << k;
}

// Validation as training draws it: a run's augmented windows take its first window's
// augmentation and share frames, so the pass runs fewer frames than the exact one, over the same
// windows, and gives the same loss every time (an unshuffled, fixed draw).
TEST(SplitPass, RunAugmentationSharesTheAugmentedWindowsFramesToo) {
  nn::Model m(nn::resolve_model_spec(testing::kSetLstm), two_threads());
  SplitPassOptions po;
  po.batch_size = 8;
  po.shared_frames = true;
  const ProfiledPass exact = profiled_pass(m, po);
  po.exact_augmentation = false;
  const ProfiledPass runs = profiled_pass(m, po);
  EXPECT_LT(runs.conv_flops, 0.8 * exact.conv_flops);
  const ProfiledPass again = profiled_pass(m, po);
  EXPECT_EQ(runs.losses.items(), exact.losses.items());
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(std::isfinite(runs.losses.per_output()[k])) << k;
    EXPECT_EQ(again.losses.per_output()[k], runs.losses.per_output()[k]) << k;
  }
}

}  // namespace
}  // namespace e2e::train
