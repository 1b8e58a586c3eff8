// The spec language: the built-in models, the canonical text, and messages that name the line.
#include "core/nn/model/model_spec.hpp"

#include <gtest/gtest.h>

#include "core/base/error.hpp"
#include "core/nn/model/model.hpp"
#include "tests/nn/tiny_models.hpp"

namespace e2e::nn {
namespace {

std::string build_error(const std::string& text) {
  try {
    Model m(parse_model_spec(text), ModelOptions{});
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kFormat) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return "";
}

const std::string kHead = "image 20x20x3\ninput m 3\n";

TEST(ModelSpec, PaperCnnHasTheDocumentedShapes) {
  Model m(resolve_model_spec("cnn"), ModelOptions{});
  const auto& layers = m.layers();
  // crop+normalise (fused), six convs, flatten, concat, four dense.
  ASSERT_EQ(layers.size(), 13u);
  EXPECT_EQ(layers[0]->out_dims().str(), "[110 x 300 x 3]");
  EXPECT_EQ(layers[1]->out_dims().str(), "[53 x 148 x 24]");
  EXPECT_EQ(layers[2]->out_dims().str(), "[25 x 72 x 36]");
  EXPECT_EQ(layers[3]->out_dims().str(), "[11 x 34 x 48]");
  EXPECT_EQ(layers[4]->out_dims().str(), "[5 x 16 x 64]");
  EXPECT_EQ(layers[5]->out_dims().str(), "[3 x 14 x 64]");
  EXPECT_EQ(layers[6]->out_dims().str(), "[1 x 12 x 64]");
  EXPECT_EQ(layers[7]->out_dims().str(), "[768]");
  EXPECT_EQ(layers[8]->out_dims().str(), "[775]");
  EXPECT_EQ(m.outputs(), 3);
  EXPECT_EQ(m.image_bytes_per_sample(), 180u * 300 * 3);
  EXPECT_EQ(m.features_per_sample(), 7u);
  EXPECT_EQ(m.parameters().infos().size(), 20u);
}

TEST(ModelSpec, PaperCnnLstmSharesTheExtractorOverFiveSteps) {
  Model m(resolve_model_spec("cnn_lstm"), ModelOptions{});
  EXPECT_EQ(m.spec().sequence, 5);
  EXPECT_EQ(m.image_bytes_per_sample(), 5u * 180 * 300 * 3);
  EXPECT_EQ(m.features_per_sample(), 35u);
  EXPECT_NE(m.parameters().find("lstm1.weight_hh"), -1);
  EXPECT_EQ(m.parameters().find("conv7.weight"), -1);
}

TEST(ModelSpec, FormatRoundTrips) {
  for (const std::string& name : builtin_model_names()) {
    const ModelSpec s = resolve_model_spec(name);
    EXPECT_EQ(parse_model_spec(format_model_spec(s)), s) << name;
  }
  const ModelSpec s = parse_model_spec(kHead +
                                       "crop left=1 right=2\nnormalise\n"
                                       "conv 8 3x5 stride=2x1 relu\nflatten\ndropout 0.25\n"
                                       "dense 4\n");
  EXPECT_EQ(parse_model_spec(format_model_spec(s)), s);
  EXPECT_NE(format_model_spec(s).find("conv 8 3x5 stride=2x1 relu"), std::string::npos);
}

TEST(ModelSpec, TheLightInputRoundTripsAndIsWrittenOnlyWhenNotRed) {
  const ModelSpec s = parse_model_spec(kHead + "light_input not_green\nflatten\ndense 3\n");
  EXPECT_EQ(s.light_input, LightInput::kNotGreen);
  EXPECT_EQ(parse_model_spec(format_model_spec(s)), s);
  EXPECT_NE(format_model_spec(s).find("light_input not_green"), std::string::npos);
  const ModelSpec red = parse_model_spec(kHead + "light_input red\nflatten\ndense 3\n");
  EXPECT_EQ(red.light_input, LightInput::kRed);
  // The paper's input is not written, so red-only checkpoints read as before the choice.
  EXPECT_EQ(format_model_spec(red).find("light_input"), std::string::npos);
  EXPECT_EQ(resolve_model_spec("cnn_lstm").light_input, LightInput::kRed);
  for (const char* bad : {"light_input yellow\n", "light_input\n", "light_input red red\n",
                          "light_input red\nlight_input red\n"}) {
    try {
      parse_model_spec(kHead + bad + "flatten\ndense 3\n");
      FAIL() << bad;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("light_input"), std::string::npos) << e.what();
    }
  }
}

TEST(ModelSpec, TheRedLightHorizonRoundTrips) {
  const ModelSpec s = parse_model_spec(kHead + "red_light_horizon 12.5\nflatten\ndense 3\n");
  EXPECT_EQ(s.red_light_horizon_m, 12.5);
  EXPECT_EQ(parse_model_spec(format_model_spec(s)), s);
  EXPECT_EQ(resolve_model_spec("cnn").red_light_horizon_m, 0);  // not given
  EXPECT_EQ(format_model_spec(resolve_model_spec("cnn")).find("red_light_horizon"),
            std::string::npos);
  for (const char* bad : {"red_light_horizon 0\n", "red_light_horizon x\n",
                          "red_light_horizon 5\nred_light_horizon 5\n"}) {
    try {
      parse_model_spec(kHead + bad + "flatten\ndense 3\n");
      FAIL() << bad;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("red_light_horizon"), std::string::npos) << e.what();
    }
  }
}

TEST(ModelSpec, SyntaxErrorsNameTheLine) {
  auto parse_error = [](const std::string& text) -> std::string {
    try {
      parse_model_spec(text);
    } catch (const Error& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_NE(parse_error(kHead + "normalise\nconv 8 3x3 strid=2\n").find("line 4"),
            std::string::npos);
  EXPECT_NE(parse_error(kHead + "normalise\nconv 8 3x3 strid=2\n").find("'strid=2'"),
            std::string::npos);
  EXPECT_NE(parse_error(kHead + "pool 2\n").find("unknown statement 'pool'"), std::string::npos);
  EXPECT_NE(parse_error(kHead + "dense -3\n").find("dense units must be a whole number"),
            std::string::npos);
  EXPECT_NE(parse_error("input m 3\nnormalise\n").find("image"), std::string::npos);
  EXPECT_NE(parse_error(kHead + "normalise\ninput late 2\n").find("before the layers"),
            std::string::npos);
  EXPECT_NE(parse_error(kHead + "dropout 1.5\n").find("[0, 1)"), std::string::npos);
  EXPECT_NE(parse_error(kHead + "normalise\noutput a\ndense 2\n").find("nothing may follow"),
            std::string::npos);
  try {
    resolve_model_spec("cnnn");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown model 'cnnn'"), std::string::npos);
  }
}

TEST(ModelSpec, LayersThatDoNotFitNameTheLine) {
  EXPECT_NE(build_error(kHead + "normalise\nconv 4 30x3\nflatten\ndense 2\n").find("line 4"),
            std::string::npos);
  EXPECT_NE(build_error(kHead + "normalise\nconv 4 30x3\nflatten\ndense 2\n").find("larger than"),
            std::string::npos);
  EXPECT_NE(build_error(kHead + "normalise\ndense 4\n").find("add flatten"), std::string::npos);
  EXPECT_NE(build_error(kHead + "normalise\nflatten\nconcat speed\ndense 2\n")
                .find("no input named 'speed' (declared: m)"),
            std::string::npos);
  EXPECT_NE(build_error(kHead + "sequence 3\nnormalise\nflatten\ndense 2\n").find("needs an lstm"),
            std::string::npos);
  EXPECT_NE(build_error(kHead + "normalise\nflatten\ndense 2\noutput a b c\n")
                .find("output names 3 values but the last layer gives 2"),
            std::string::npos);
  EXPECT_NE(build_error(kHead + "conv 4 3x3\nflatten\ndense 2\n").find("first layer"),
            std::string::npos);
  EXPECT_NE(build_error(kHead + "crop top=20\n").find("removes the whole"), std::string::npos);
  EXPECT_NE(build_error(kHead + "normalise\nconv 2 3x3\n").find("must end in a flat vector"),
            std::string::npos);
}

}  // namespace
}  // namespace e2e::nn
