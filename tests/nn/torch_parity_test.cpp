// The paper's CNN and CNN-LSTM against PyTorch (fixtures from tests/nn/make_torch_reference.py):
// outputs, loss, every gradient and the weights after ten Adam steps, each within a normalised
// error (max |ours - torch| / max |torch|) of 1e-4.
#include <gtest/gtest.h>

#include <iostream>
#include <string>
#include <vector>

#include "core/nn/model/model.hpp"
#include "tests/nn/reference_fixture.hpp"

namespace e2e::nn {
namespace {

using testing::Fixture;
using testing::normalised_error;

constexpr double kTolerance = 1e-4;

std::string fixture_path(const std::string& model) {
  return std::string(E2E_TEST_DATA_DIR) + "/nn/torch_reference_" + model + ".bin";
}

// Sets every weight to the script's generated value, through the PyTorch layout.
void load_reference_weights(Model& m) {
  ParameterSet& p = m.parameters();
  for (std::size_t id = 0; id < p.infos().size(); ++id) {
    const ParameterInfo& info = p.infos()[id];
    const std::vector<float> w = testing::reference_weights(info.name, info.export_shape());
    from_export_layout(info, w.data(), p.value(static_cast<int>(id)));
  }
  p.mark_changed();
}

std::vector<float> exported(const ParameterInfo& info, const float* internal) {
  std::vector<float> out(info.size);
  to_export_layout(info, internal, out.data());
  return out;
}

void expect_close(const std::string& what, const std::vector<float>& ours,
                  const testing::RefTensor& ref) {
  ASSERT_EQ(ours.size(), ref.data.size()) << what << ": size differs from the fixture";
  const double err = normalised_error(ours, ref.data);
  std::cout << "  " << what << " normalised error " << err << "\n";
  EXPECT_LT(err, kTolerance) << what;
}

void check_model(const std::string& name) {
  Fixture fx;
  try {
    fx = testing::read_fixture(fixture_path(name));
  } catch (const std::exception& e) {
    FAIL() << e.what();
  }
  ASSERT_EQ(fx.model, name);
  ModelOptions options;
  options.threads = 2;
  Model m(resolve_model_spec(name), options);
  ASSERT_EQ(fx.steps, m.spec().sequence);
  const int n = fx.batch;
  const std::vector<std::uint8_t> images =
      testing::pattern_bytes("image", n * m.image_bytes_per_sample());
  const std::vector<float>& features = fx.at("input.features").data;
  const std::vector<float>& targets = fx.at("input.targets").data;
  const BatchView batch{n, images.data(), images.size(), features.data(), features.size()};
  load_reference_weights(m);

  std::vector<float> out(static_cast<std::size_t>(n) * m.outputs());
  m.predict(batch, out.data(), out.size());
  expect_close("output", out, fx.at("output"));
  const double loss = m.compute_gradients(batch, targets.data(), targets.size());
  expect_close("loss", {static_cast<float>(loss)}, fx.at("loss"));
  const ParameterSet& p = m.parameters();
  for (std::size_t id = 0; id < p.infos().size(); ++id) {
    const ParameterInfo& info = p.infos()[id];
    expect_close("grad " + info.name, exported(info, p.grad(static_cast<int>(id))),
                 fx.at("grad/" + info.name));
  }

  load_reference_weights(m);
  m.optimizer().reset(p.count());
  for (int step = 0; step < 10; ++step) m.train_step(batch, targets.data(), targets.size());
  for (std::size_t id = 0; id < p.infos().size(); ++id) {
    const ParameterInfo& info = p.infos()[id];
    expect_close("adam10 " + info.name, exported(info, p.value(static_cast<int>(id))),
                 fx.at("adam10/" + info.name));
  }
}

TEST(TorchParity, Cnn) {
  check_model("cnn");
}
TEST(TorchParity, CnnLstm) {
  check_model("cnn_lstm");
}

}  // namespace
}  // namespace e2e::nn
