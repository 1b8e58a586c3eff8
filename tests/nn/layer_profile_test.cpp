// The per-layer profile behind `bench train --profile`: exact FLOP counts per layer, time only
// while profiling, and no effect on what the model computes.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/nn/model/model.hpp"
#include "tests/nn/model_test_support.hpp"
#include "tests/nn/tiny_models.hpp"

namespace e2e::nn {
namespace {

using testing::kTinyCnn;
using testing::kTinyLstm;
using testing::make_inputs;
using testing::values_of;

ModelOptions two_threads() {
  ModelOptions o;
  o.seed = 3;
  o.threads = 2;
  return o;
}

const LayerProfile& profile_of(const Model& m, const std::string& name) {
  for (std::size_t i = 0; i < m.layers().size(); ++i)
    if (m.layers()[i]->name() == name) return m.layer_profile()[i];
  throw std::runtime_error("no layer " + name);
}

// tiny_cnn: 12x16x3 cropped to 10x16x3; conv1 4 filters 3x3 stride 2 gives 4x7 pixels of a
// 27-value patch, conv2 6 filters 3x3 on 4x7x4 gives 2x5 pixels of 36 values; dense1 takes the
// 60 flattened values and 7 inputs to 8 units, dense2 8 to 3.
TEST(LayerProfile, CountsEachLayersFlopsExactly) {
  Model m(resolve_model_spec(kTinyCnn), two_threads());
  const int n = 4;
  const auto in = make_inputs(m, n, 1);
  const std::vector<float> t(n * 3, 0.2f);
  m.set_profiling(true);
  m.train_step(in.view(), t.data(), t.size());
  m.train_step(in.view(), t.data(), t.size());
  const double steps = 2;
  const double conv1 = 2.0 * n * 28 * 4 * 27, conv2 = 2.0 * n * 10 * 6 * 36;
  EXPECT_DOUBLE_EQ(profile_of(m, "conv1").forward_flops, steps * conv1);
  // The first convolution needs no input gradient: its weight gradient alone.
  EXPECT_DOUBLE_EQ(profile_of(m, "conv1").backward_flops, steps * conv1);
  EXPECT_DOUBLE_EQ(profile_of(m, "conv2").forward_flops, steps * conv2);
  EXPECT_DOUBLE_EQ(profile_of(m, "conv2").backward_flops, steps * 2 * conv2);
  const double dense1 = 2.0 * n * 67 * 8;
  EXPECT_DOUBLE_EQ(profile_of(m, "dense1").forward_flops, steps * dense1);
  EXPECT_DOUBLE_EQ(profile_of(m, "dense1").backward_flops, steps * 2 * dense1);
  EXPECT_DOUBLE_EQ(profile_of(m, "dense2").forward_flops, steps * 2.0 * n * 8 * 3);
  for (const char* name : {"conv1", "conv2", "dense1"}) {
    EXPECT_GT(profile_of(m, name).forward_s, 0.0) << name;
    EXPECT_GT(profile_of(m, name).backward_s, 0.0) << name;
  }
}

TEST(LayerProfile, CountsTheLstmsGateProducts) {
  Model m(resolve_model_spec(kTinyLstm), two_threads());
  const int n = 3;
  const auto in = make_inputs(m, n, 2);
  const std::vector<float> out_shape(n * 3);
  std::vector<float> out(out_shape.size());
  m.set_profiling(true);
  m.predict(in.view(), out.data(), out.size());
  // 3 samples x 3 steps, each step (8 inputs + 5 hidden) x 4 gates x 5 units.
  EXPECT_DOUBLE_EQ(profile_of(m, "lstm1").forward_flops, 2.0 * n * 3 * (8 + 5) * 4 * 5);
  EXPECT_DOUBLE_EQ(profile_of(m, "lstm1").backward_flops, 0.0);
}

TEST(LayerProfile, GathersOnlyWhileOnAndOnClearsIt) {
  Model m(resolve_model_spec(kTinyCnn), two_threads());
  const auto in = make_inputs(m, 2, 1);
  const std::vector<float> t(6, 0.2f);
  m.set_profiling(true);
  m.train_step(in.view(), t.data(), t.size());
  m.set_profiling(false);
  const double kept = profile_of(m, "conv1").forward_flops;
  const double kept_s = profile_of(m, "conv1").forward_s;
  m.train_step(in.view(), t.data(), t.size());
  EXPECT_EQ(profile_of(m, "conv1").forward_flops, kept);
  EXPECT_EQ(profile_of(m, "conv1").forward_s, kept_s);
  m.set_profiling(true);
  EXPECT_EQ(profile_of(m, "conv1").forward_flops, 0.0);
  EXPECT_EQ(profile_of(m, "conv1").forward_s, 0.0);
}

TEST(LayerProfile, ProfilingChangesNoResult) {
  for (const std::string& spec : {kTinyCnn, kTinyLstm}) {
    auto run = [&](bool profile) {
      Model m(resolve_model_spec(spec), two_threads());
      m.set_profiling(profile);
      const auto in = make_inputs(m, 6, 4);
      const std::vector<float> t(18, 0.4f);
      for (int step = 0; step < 3; ++step) m.train_step(in.view(), t.data(), t.size());
      return values_of(m);
    };
    EXPECT_EQ(run(true), run(false)) << spec;
  }
}

}  // namespace
}  // namespace e2e::nn
