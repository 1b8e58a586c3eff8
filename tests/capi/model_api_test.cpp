// The model part of the C ABI, used as a C program would: statuses, messages, size queries,
// parameter structs, files, and every bad input the header names.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "e2e/e2e.h"

namespace {

const char* kTiny =
    "image 12x16x3\n"
    "input measurements 3\n"
    "input hlc 4\n"
    "crop top=2\n"
    "normalise\n"
    "conv 4 3x3 stride=2 relu\n"
    "flatten\n"
    "concat measurements hlc\n"
    "dense 8 relu\n"
    "dense 3\n";

std::string last_error() {
  return e2e_last_error();
}

struct Batch {
  size_t samples;
  std::vector<uint8_t> images;
  std::vector<float> features, targets;
};

Batch make_batch(e2e_model_t* m, size_t samples) {
  Batch b;
  b.samples = samples;
  size_t ib = 0, fc = 0, oc = 0;
  EXPECT_EQ(e2e_model_input_sizes(m, samples, &ib, &fc, &oc), E2E_OK);
  b.images.resize(ib);
  for (size_t i = 0; i < ib; ++i) b.images[i] = static_cast<uint8_t>((i * 131) % 251);
  b.features.resize(fc);
  for (size_t i = 0; i < fc; ++i) b.features[i] = static_cast<float>(i % 7) / 7.0f;
  b.targets.resize(oc);
  for (size_t i = 0; i < oc; ++i) b.targets[i] = static_cast<float>(i % 3) * 0.25f;
  return b;
}

class ModelApi : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(e2e_model_default_params(&params_), E2E_OK);
    params_.threads = 2;
    ASSERT_EQ(e2e_model_create(kTiny, &params_, &model_), E2E_OK) << last_error();
    dir_ = std::filesystem::temp_directory_path() /
           ("e2e_capi_model_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    EXPECT_EQ(e2e_model_destroy(model_), E2E_OK);
    std::filesystem::remove_all(dir_);
  }
  std::string path(const char* name) const { return (dir_ / name).string(); }
  std::vector<float> predict(e2e_model_t* m, const Batch& b) {
    std::vector<float> out(b.samples * 3);
    EXPECT_EQ(e2e_model_predict(m, b.samples, b.images.data(), b.images.size(), b.features.data(),
                                b.features.size(), out.data(), out.size(), nullptr),
              E2E_OK)
        << last_error();
    return out;
  }

  e2e_model_params_t params_{};
  e2e_model_t* model_ = nullptr;
  std::filesystem::path dir_;
};

TEST_F(ModelApi, DefaultsAreKerasAdam) {
  e2e_model_params_t p;
  ASSERT_EQ(e2e_model_default_params(&p), E2E_OK);
  EXPECT_EQ(p.struct_size, sizeof(p));
  EXPECT_EQ(p.threads, 0u);
  EXPECT_DOUBLE_EQ(p.learning_rate, 1e-3);
  EXPECT_DOUBLE_EQ(p.beta1, 0.9);
  EXPECT_DOUBLE_EQ(p.beta2, 0.999);
  EXPECT_DOUBLE_EQ(p.epsilon, 1e-7);
  EXPECT_EQ((e2e_model_default_params)(nullptr), E2E_ERR_INVALID_ARG);  // the exported symbol
}

TEST_F(ModelApi, BuiltInModelsAndInfo) {
  e2e_model_t* cnn = nullptr;
  ASSERT_EQ(e2e_model_create("cnn_lstm", nullptr, &cnn), E2E_OK) << last_error();
  e2e_model_info_t info;
  info.struct_size = sizeof(info);
  ASSERT_EQ(e2e_model_get_info(cnn, &info), E2E_OK);
  EXPECT_EQ(info.sequence_length, 5u);
  EXPECT_EQ(info.image_height, 180u);
  EXPECT_EQ(info.image_width, 300u);
  EXPECT_EQ(info.image_channels, 3u);
  EXPECT_EQ(info.features_per_step, 7u);
  EXPECT_EQ(info.outputs, 3u);
  EXPECT_GE(info.threads, 1u);
  EXPECT_GT(info.parameter_count, 200000u);
  size_t needed = 0;
  ASSERT_EQ(e2e_model_spec(cnn, nullptr, 0, &needed), E2E_OK);
  std::string spec(needed, '\0');
  ASSERT_EQ(e2e_model_spec(cnn, spec.data(), spec.size(), &needed), E2E_OK);
  EXPECT_NE(spec.find("lstm 10"), std::string::npos);
  EXPECT_EQ(e2e_model_destroy(cnn), E2E_OK);
  EXPECT_EQ(e2e_model_destroy(nullptr), E2E_OK);
}

TEST_F(ModelApi, BadSpecsAndArguments) {
  e2e_model_t* m = reinterpret_cast<e2e_model_t*>(0x1);
  EXPECT_EQ(e2e_model_create("image 4x4x1\nnormalise\nconv 2 9x9\n", nullptr, &m), E2E_ERR_FORMAT);
  EXPECT_EQ(m, nullptr);
  EXPECT_NE(last_error().find("e2e_model_create: model spec line 3"), std::string::npos)
      << last_error();
  EXPECT_EQ(e2e_model_create("resnet", nullptr, &m), E2E_ERR_INVALID_ARG);
  EXPECT_NE(last_error().find("unknown model 'resnet'"), std::string::npos);
  EXPECT_EQ(e2e_model_create(nullptr, nullptr, &m), E2E_ERR_INVALID_ARG);
  EXPECT_EQ(e2e_model_create("cnn", nullptr, nullptr), E2E_ERR_INVALID_ARG);
  e2e_model_params_t p = params_;
  p.struct_size = sizeof(p) + 8;
  EXPECT_EQ(e2e_model_create("cnn", &p, &m), E2E_ERR_ABI_MISMATCH);
  p.struct_size = 0;
  EXPECT_EQ(e2e_model_create("cnn", &p, &m), E2E_ERR_INVALID_ARG);
  p = params_;
  p.beta1 = 1.0;
  EXPECT_EQ(e2e_model_create("cnn", &p, &m), E2E_ERR_INVALID_ARG);
  EXPECT_NE(last_error().find("params.beta1"), std::string::npos);
  // An older, shorter struct (threads and seed only) gets the defaults for the rest.
  p = params_;
  p.struct_size = offsetof(e2e_model_params_t, learning_rate);
  p.learning_rate = -5;
  ASSERT_EQ(e2e_model_create(kTiny, &p, &m), E2E_OK) << last_error();
  EXPECT_EQ(e2e_model_destroy(m), E2E_OK);
  e2e_model_info_t info;
  info.struct_size = sizeof(info) + 4;
  EXPECT_EQ(e2e_model_get_info(model_, &info), E2E_ERR_ABI_MISMATCH);
  EXPECT_EQ(e2e_model_get_info(nullptr, &info), E2E_ERR_INVALID_ARG);
}

TEST_F(ModelApi, PredictTrainEvaluate) {
  const Batch b = make_batch(model_, 4);
  size_t needed = 0;
  ASSERT_EQ(e2e_model_predict(model_, 4, b.images.data(), b.images.size(), b.features.data(),
                              b.features.size(), nullptr, 0, &needed),
            E2E_OK);
  EXPECT_EQ(needed, 12u);
  const std::vector<float> before = predict(model_, b);
  float first = 0, loss = 0;
  for (int step = 0; step < 30; ++step) {
    ASSERT_EQ(e2e_model_train_step(model_, 4, b.images.data(), b.images.size(), b.features.data(),
                                   b.features.size(), b.targets.data(), b.targets.size(), &loss),
              E2E_OK)
        << last_error();
    if (step == 0) first = loss;
  }
  float eval = 0;
  ASSERT_EQ(e2e_model_evaluate_loss(model_, 4, b.images.data(), b.images.size(), b.features.data(),
                                    b.features.size(), b.targets.data(), b.targets.size(), &eval),
            E2E_OK);
  EXPECT_LT(eval, first);
  EXPECT_NE(predict(model_, b), before);
  const float w[3] = {1, 2, 0.5f};
  EXPECT_EQ(e2e_model_set_loss_weights(model_, w, 3), E2E_OK);
  EXPECT_EQ(e2e_model_set_loss_weights(model_, w, 2), E2E_ERR_INVALID_ARG);
}

TEST_F(ModelApi, WrongShapesNaNAndSmallBuffersAreErrors) {
  Batch b = make_batch(model_, 2);
  std::vector<float> out(6);
  EXPECT_EQ(e2e_model_predict(model_, 2, b.images.data(), b.images.size() - 3, b.features.data(),
                              b.features.size(), out.data(), out.size(), nullptr),
            E2E_ERR_INVALID_ARG);
  EXPECT_NE(last_error().find("images has 1149 bytes"), std::string::npos) << last_error();
  EXPECT_EQ(e2e_model_predict(model_, 2, b.images.data(), b.images.size(), b.features.data(),
                              b.features.size(), out.data(), 5, nullptr),
            E2E_ERR_BUFFER_TOO_SMALL);
  EXPECT_EQ(e2e_model_predict(model_, 2, nullptr, b.images.size(), b.features.data(),
                              b.features.size(), out.data(), 6, nullptr),
            E2E_ERR_INVALID_ARG);
  b.features[3] = NAN;
  EXPECT_EQ(e2e_model_predict(model_, 2, b.images.data(), b.images.size(), b.features.data(),
                              b.features.size(), out.data(), 6, nullptr),
            E2E_ERR_INVALID_ARG);
  EXPECT_NE(last_error().find("features[3] is NaN (sample 0, step 0, hlc[0])"), std::string::npos)
      << last_error();
  b.features[3] = 0;
  b.targets[5] = INFINITY;
  float loss = -1;
  EXPECT_EQ(e2e_model_train_step(model_, 2, b.images.data(), b.images.size(), b.features.data(),
                                 b.features.size(), b.targets.data(), b.targets.size(), &loss),
            E2E_ERR_INVALID_ARG);
  EXPECT_NE(last_error().find("targets[5] is infinite"), std::string::npos) << last_error();
  EXPECT_EQ(e2e_model_train_step(model_, 0, b.images.data(), 0, b.features.data(), 0,
                                 b.targets.data(), 0, &loss),
            E2E_ERR_INVALID_ARG);
}

TEST_F(ModelApi, CheckpointsAndNpz) {
  const Batch b = make_batch(model_, 3);
  float loss = 0;
  ASSERT_EQ(e2e_model_train_step(model_, 3, b.images.data(), b.images.size(), b.features.data(),
                                 b.features.size(), b.targets.data(), b.targets.size(), &loss),
            E2E_OK);
  ASSERT_EQ(e2e_model_save(model_, path("m.e2e").c_str()), E2E_OK) << last_error();
  e2e_model_t* loaded = nullptr;
  ASSERT_EQ(e2e_model_load(path("m.e2e").c_str(), &params_, &loaded), E2E_OK) << last_error();
  EXPECT_EQ(predict(loaded, b), predict(model_, b));
  ASSERT_EQ(e2e_model_export_npz(model_, path("w.npz").c_str()), E2E_OK) << last_error();
  e2e_model_t* other = nullptr;
  params_.seed = 99;
  ASSERT_EQ(e2e_model_create(kTiny, &params_, &other), E2E_OK);
  EXPECT_NE(predict(other, b), predict(model_, b));
  ASSERT_EQ(e2e_model_import_npz(other, path("w.npz").c_str()), E2E_OK) << last_error();
  EXPECT_EQ(predict(other, b), predict(model_, b));
  ASSERT_EQ(e2e_model_load_weights(other, path("m.e2e").c_str()), E2E_OK) << last_error();
  e2e_model_t* cnn = nullptr;
  ASSERT_EQ(e2e_model_create("cnn", &params_, &cnn), E2E_OK);
  EXPECT_EQ(e2e_model_load_weights(cnn, path("m.e2e").c_str()), E2E_ERR_FORMAT);
  EXPECT_NE(last_error().find("mismatched"), std::string::npos) << last_error();
  EXPECT_EQ(e2e_model_import_npz(cnn, path("w.npz").c_str()), E2E_ERR_FORMAT);
  EXPECT_NE(last_error().find("mismatched"), std::string::npos) << last_error();
  EXPECT_EQ(e2e_model_destroy(cnn), E2E_OK);
  EXPECT_EQ(e2e_model_destroy(other), E2E_OK);
  EXPECT_EQ(e2e_model_destroy(loaded), E2E_OK);
}

TEST_F(ModelApi, BadCheckpointFilesSayWhatIsWrong) {
  ASSERT_EQ(e2e_model_save(model_, path("m.e2e").c_str()), E2E_OK);
  const std::uintmax_t size = std::filesystem::file_size(path("m.e2e"));
  e2e_model_t* m = nullptr;
  EXPECT_EQ(e2e_model_load(path("missing.e2e").c_str(), nullptr, &m), E2E_ERR_IO);
  std::filesystem::resize_file(path("m.e2e"), size / 2);
  EXPECT_EQ(e2e_model_load(path("m.e2e").c_str(), nullptr, &m), E2E_ERR_FORMAT);
  EXPECT_NE(last_error().find("truncated"), std::string::npos) << last_error();
  ASSERT_EQ(e2e_model_save(model_, path("m.e2e").c_str()), E2E_OK);
  {
    std::FILE* f = std::fopen(path("m.e2e").c_str(), "r+b");
    std::fseek(f, static_cast<long>(size) - 100, SEEK_SET);
    const int byte = std::fgetc(f);
    std::fseek(f, static_cast<long>(size) - 100, SEEK_SET);
    std::fputc(byte ^ 0xFF, f);
    std::fclose(f);
  }
  EXPECT_EQ(e2e_model_load(path("m.e2e").c_str(), nullptr, &m), E2E_ERR_FORMAT);
  EXPECT_NE(last_error().find("corrupt"), std::string::npos) << last_error();
  EXPECT_EQ(m, nullptr);
}

}  // namespace

namespace {

TEST_F(ModelApi, LayerProfileWithSizeQueryAndOlderStructs) {
  Batch b = make_batch(model_, 4);
  float loss = 0;
  size_t count = 0;
  ASSERT_EQ(e2e_model_layer_profile(model_, nullptr, 0, sizeof(e2e_layer_profile_t), &count),
            E2E_OK);
  // crop (with the normalisation folded in), conv, flatten, concat, dense, dense
  ASSERT_EQ(count, 6u);
  ASSERT_EQ(e2e_model_set_profiling(model_, 1), E2E_OK);
  ASSERT_EQ(
      e2e_model_train_step(model_, b.samples, b.images.data(), b.images.size(), b.features.data(),
                           b.features.size(), b.targets.data(), b.targets.size(), &loss),
      E2E_OK);
  std::vector<e2e_layer_profile_t> out(count);
  EXPECT_EQ(
      e2e_model_layer_profile(model_, out.data(), count - 1, sizeof(e2e_layer_profile_t), &count),
      E2E_ERR_BUFFER_TOO_SMALL);
  ASSERT_EQ(e2e_model_layer_profile(model_, out.data(), count, sizeof(e2e_layer_profile_t), &count),
            E2E_OK)
      << last_error();
  EXPECT_STREQ(out[1].name, "conv1");
  EXPECT_EQ(out[1].struct_size, sizeof(e2e_layer_profile_t));
  EXPECT_DOUBLE_EQ(out[1].forward_flops, 2.0 * 4 * 28 * 4 * 27);
  EXPECT_GT(out[1].forward_s, 0.0);
  EXPECT_EQ(out[0].forward_flops, 0.0);  // a crop multiplies nothing

  // A caller built when the struct ended after forward_s: entries at its stride, only its bytes.
  const size_t old_size = offsetof(e2e_layer_profile_t, backward_s);
  std::vector<unsigned char> old(old_size * count + 8, 0xAB);
  ASSERT_EQ(e2e_model_layer_profile(model_, reinterpret_cast<e2e_layer_profile_t*>(old.data()),
                                    count, old_size, &count),
            E2E_OK);
  e2e_layer_profile_t second{};
  std::memcpy(&second, old.data() + 1 * old_size, old_size);
  EXPECT_STREQ(second.name, "conv1");
  EXPECT_EQ(second.struct_size, old_size);
  for (size_t i = old_size * count; i < old.size(); ++i) EXPECT_EQ(old[i], 0xAB) << i;

  EXPECT_EQ(
      e2e_model_layer_profile(model_, out.data(), count, sizeof(e2e_layer_profile_t) + 8, &count),
      E2E_ERR_ABI_MISMATCH);
  EXPECT_EQ(e2e_model_layer_profile(model_, out.data(), count, 2, &count), E2E_ERR_INVALID_ARG);
  EXPECT_EQ(e2e_model_set_profiling(nullptr, 1), E2E_ERR_INVALID_ARG);
}

}  // namespace

namespace {

TEST_F(ModelApi, InputSizesThatOverflowAreRefused) {
  size_t ib = 7, fc = 7, oc = 7;
  const size_t huge = std::numeric_limits<size_t>::max() / 100;  // x 576 image bytes wraps
  EXPECT_EQ(e2e_model_input_sizes(model_, huge, &ib, &fc, &oc), E2E_ERR_INVALID_ARG);
  EXPECT_NE(last_error().find("overflows"), std::string::npos) << last_error();
  EXPECT_EQ(ib, 7u);  // nothing written
  ASSERT_EQ(e2e_model_input_sizes(model_, 3, &ib, &fc, &oc), E2E_OK);
  EXPECT_EQ(ib, 3u * 12 * 16 * 3);
  EXPECT_EQ(oc, 9u);
}

}  // namespace
