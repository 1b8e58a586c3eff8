// Training behaviour: a synthetic task is learned, runs are deterministic, every kernel path
// trains alike, bad inputs are refused, and a training step allocates nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <limits>

#include "core/base/error.hpp"
#include "core/nn/kernels/cpu_isa.hpp"
#include "core/nn/model/model.hpp"
#include "tests/nn/allocation_counter.hpp"
#include "tests/nn/isa_scope.hpp"
#include "tests/nn/model_test_support.hpp"
#include "tests/nn/tiny_models.hpp"

namespace e2e::nn {
namespace {

using testing::Inputs;
using testing::kTinyCnn;
using testing::kTinyLstm;
using testing::make_inputs;
using testing::values_of;

ModelOptions options(std::uint64_t seed, int threads = 2) {
  ModelOptions o;
  o.seed = seed;
  o.threads = threads;
  return o;
}

// Targets from a fixed random network of the same architecture (the "teacher").
std::vector<float> teacher_targets(const std::string& spec, const Inputs& in) {
  Model teacher(resolve_model_spec(spec), options(1234));
  std::vector<float> t(static_cast<std::size_t>(in.samples) * teacher.outputs());
  teacher.predict(in.view(), t.data(), t.size());
  return t;
}

TEST(ModelTraining, SyntheticTaskLossFallsTenfold) {
  for (const std::string& spec : {kTinyCnn, kTinyLstm}) {
    Model m(resolve_model_spec(spec), options(1));
    const Inputs in = make_inputs(m, 64, 9);
    const std::vector<float> t = teacher_targets(spec, in);
    const double start = m.evaluate_loss(in.view(), t.data(), t.size());
    for (int step = 0; step < 400; ++step) m.train_step(in.view(), t.data(), t.size());
    const double end = m.evaluate_loss(in.view(), t.data(), t.size());
    std::cout << "  " << m.spec().name << ": loss " << start << " -> " << end << "\n";
    EXPECT_LT(end, start / 10) << m.spec().name;
  }
}

TEST(ModelTraining, SameSeedAndThreadsGiveIdenticalWeights) {
  for (const std::string& spec : {kTinyCnn, kTinyLstm}) {
    auto run = [&](std::uint64_t seed) {
      Model m(resolve_model_spec(spec), options(seed));
      const Inputs in = make_inputs(m, 8, 3);
      const std::vector<float> t(8 * 3, 0.3f);
      for (int step = 0; step < 5; ++step) m.train_step(in.view(), t.data(), t.size());
      return values_of(m);
    };
    EXPECT_EQ(run(7), run(7));
    EXPECT_NE(run(7), run(8));
  }
}

// The paper's CNN on every instruction set: the same step from the same weights.
TEST(ModelTraining, EveryKernelPathTrainsAlike) {
  Model probe(resolve_model_spec("cnn"), options(3));
  const Inputs in = make_inputs(probe, 2, 4);
  const std::vector<float> t{0.1f, 0.5f, 0.0f, -0.2f, 0.3f, 1.0f};
  std::vector<std::vector<float>> results;
  std::vector<double> losses;
  for (Isa isa : {Isa::kPortable, Isa::kAvx2, Isa::kAvx512}) {
    if (!cpu_supports(isa)) continue;
    IsaScope scope(isa);
    Model m(resolve_model_spec("cnn"), options(3));
    losses.push_back(m.compute_gradients(in.view(), t.data(), t.size()));
    results.emplace_back(m.parameters().grads(), m.parameters().grads() + m.parameters().count());
  }
  for (std::size_t r = 1; r < results.size(); ++r) {
    EXPECT_NEAR(losses[r], losses[0], 1e-6 * std::abs(losses[0]));
    double worst = 0, scale = 0;
    for (std::size_t i = 0; i < results[0].size(); ++i) {
      worst = std::max(worst, double(std::abs(results[r][i] - results[0][i])));
      scale = std::max(scale, double(std::abs(results[0][i])));
    }
    EXPECT_LT(worst / scale, 1e-4) << "path " << r;
  }
}

// Batch-1 inference cuts images into parts of output rows between threads (also an odd number
// of frames): the result must not depend on the thread count.
TEST(ModelTraining, InferenceSplitsImagesAcrossThreadsExactly) {
  for (const std::string& spec : {std::string("cnn"), kTinyLstm}) {
    for (int samples : {1, 3}) {
      Model one(resolve_model_spec(spec), options(2, 1));
      Model two(resolve_model_spec(spec), options(2, 2));
      Model three(resolve_model_spec(spec), options(2, 3));
      const Inputs in = make_inputs(one, samples, 5);
      std::vector<float> a(3 * samples), b(3 * samples), c(3 * samples);
      one.predict(in.view(), a.data(), a.size());
      two.predict(in.view(), b.data(), b.size());
      three.predict(in.view(), c.data(), c.size());
      EXPECT_EQ(a, b) << spec << " " << samples;
      EXPECT_EQ(a, c) << spec << " " << samples;
    }
  }
}

std::string error_of(const std::function<void()>& f, ErrorCode code = ErrorCode::kInvalidArg) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), code) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

TEST(ModelTraining, BadInputsAreRefusedWithTheReason) {
  Model m(resolve_model_spec(kTinyLstm), options(1));
  Inputs in = make_inputs(m, 2, 1);
  std::vector<float> t(6, 0.0f), out(6);
  BatchView v = in.view();
  v.image_bytes -= 1;
  EXPECT_NE(
      error_of([&] {
        m.predict(v, out.data(), out.size());
      }).find("images has 3455 bytes; 2 samples of this model need 2 x 3 x 12 x 16 x 3 = 3456"),
      std::string::npos);
  v = in.view();
  v.feature_count = 7;
  EXPECT_NE(error_of([&] { m.predict(v, out.data(), out.size()); }).find("measurements 3 + hlc 4"),
            std::string::npos);
  in.features[7 + 2] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(error_of([&] {
              m.predict(in.view(), out.data(), out.size());
            }).find("features[9] is NaN (sample 0, step 1, measurements[2])"),
            std::string::npos);
  in.features[9] = 0.5f;
  t[4] = std::numeric_limits<float>::infinity();
  EXPECT_NE(error_of([&] {
              m.train_step(in.view(), t.data(), t.size());
            }).find("targets[4] is infinite (sample 1, output 1)"),
            std::string::npos);
  t[4] = 0;
  EXPECT_NE(error_of([&] { m.train_step(in.view(), t.data(), 5); }).find("targets has 5 floats"),
            std::string::npos);
  EXPECT_NE(error_of([&] { m.predict(in.view(), out.data(), 5); }, ErrorCode::kBufferTooSmall)
                .find("need 6"),
            std::string::npos);
  v = in.view();
  v.samples = 0;
  EXPECT_NE(error_of([&] { m.predict(v, out.data(), out.size()); }).find("at least 1"),
            std::string::npos);
  const float w[2] = {1, 1};
  EXPECT_NE(error_of([&] { m.set_loss_weights(w, 2); }).find("3 outputs"), std::string::npos);
  // Nothing was trained by the refused calls.
  EXPECT_EQ(m.optimizer().steps(), 0u);
}

TEST(ModelTraining, LossWeightsScaleEachOutput) {
  Model m(resolve_model_spec(kTinyCnn), options(1));
  const Inputs in = make_inputs(m, 4, 1);
  std::vector<float> out(12);
  m.predict(in.view(), out.data(), out.size());
  std::vector<float> t = out;
  t[1] += 1.0f;  // only output 1 of sample 0 is off, by 1
  const float w[3] = {1, 4, 1};
  m.set_loss_weights(w, 3);
  EXPECT_NEAR(m.evaluate_loss(in.view(), t.data(), t.size()), 4.0 / 12, 1e-6);
}

TEST(ModelTraining, ClippingBoundsTheGradientNorm) {
  Model m(resolve_model_spec(kTinyCnn), options(1));
  m.set_clip_norm(1e-3);
  const Inputs in = make_inputs(m, 4, 1);
  const std::vector<float> t(12, 5.0f);
  m.train_step(in.view(), t.data(), t.size());
  EXPECT_GT(m.last_gradient_norm(), 1e-3);
  double sum = 0;
  for (std::size_t i = 0; i < m.parameters().count(); ++i) {
    const double g = static_cast<double>(m.parameters().grads()[i]);
    sum += g * g;
  }
  EXPECT_NEAR(std::sqrt(sum), 1e-3, 1e-7);
}

TEST(ModelTraining, ATrainingStepAllocatesNothing) {
  for (const std::string& spec : {std::string("cnn"), kTinyLstm}) {
    Model m(resolve_model_spec(spec), options(1));
    const Inputs in = make_inputs(m, 2, 1);
    const std::vector<float> t(6, 0.1f);
    std::vector<float> out(6);
    m.train_step(in.view(), t.data(), t.size());  // lays out the arena
    testing::AllocationCounter count;
    m.train_step(in.view(), t.data(), t.size());
    m.predict(in.view(), out.data(), out.size());
    m.evaluate_loss(in.view(), t.data(), t.size());
    EXPECT_EQ(count.allocations(), 0u) << spec;
  }
}

}  // namespace
}  // namespace e2e::nn
