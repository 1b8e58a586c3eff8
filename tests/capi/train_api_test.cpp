// The training part of the C ABI used as a C program would: defaults, NULLs, struct sizes and
// the bad files the header names (a missing set, a missing or corrupt checkpoint). Training
// itself is tested in tests/train and through Python in bindings_tests/test_train.py.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "e2e/e2e.h"

namespace {

namespace fs = std::filesystem;

std::string temp_dir(const std::string& name) {
  const fs::path d =
      fs::path(::testing::TempDir()) / ("e2e_train_api_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

bool error_has(const std::string& part) {
  return std::string(e2e_last_error()).find(part) != std::string::npos;
}

TEST(TrainApi, DefaultsAreThePapersSettings) {
  e2e_train_params_t p;
  ASSERT_EQ(e2e_train_default_params(&p), E2E_OK);
  EXPECT_EQ(p.struct_size, sizeof(p));
  EXPECT_STREQ(p.model, "cnn");
  EXPECT_EQ(p.epochs, 100);
  EXPECT_EQ(p.batch_size, 32);
  EXPECT_DOUBLE_EQ(p.learning_rate, 1e-3);
  EXPECT_EQ(p.patience, 0);
  EXPECT_EQ(p.resume, 0);
  EXPECT_EQ(p.max_batches, 0);
  EXPECT_EQ(p.set_dir, nullptr);
  e2e_test_loss_params_t t;
  ASSERT_EQ(e2e_test_loss_default_params(&t), E2E_OK);
  EXPECT_STREQ(t.split, "all");
  EXPECT_EQ(t.batch_size, 64);
  EXPECT_EQ((e2e_train_default_params)(nullptr), E2E_ERR_INVALID_ARG);  // the exported symbol
  EXPECT_EQ((e2e_test_loss_default_params)(nullptr), E2E_ERR_INVALID_ARG);
}

TEST(TrainApi, BadArgumentsAreNamed) {
  e2e_train_params_t p;
  e2e_train_default_params(&p);
  e2e_train_result_t r;
  r.struct_size = sizeof(r);
  EXPECT_EQ(e2e_train_run(nullptr, &r), E2E_ERR_INVALID_ARG);
  EXPECT_EQ(e2e_train_run(&p, nullptr), E2E_ERR_INVALID_ARG);
  EXPECT_EQ(e2e_train_run(&p, &r), E2E_ERR_INVALID_ARG);
  EXPECT_TRUE(error_has("params.set_dir is NULL")) << e2e_last_error();
  const std::string dir = temp_dir("args");
  p.set_dir = dir.c_str();
  EXPECT_EQ(e2e_train_run(&p, &r), E2E_ERR_INVALID_ARG);
  EXPECT_TRUE(error_has("params.out is NULL")) << e2e_last_error();
  const std::string run = dir + "/run";
  p.out = run.c_str();
  p.epochs = 0;
  EXPECT_EQ(e2e_train_run(&p, &r), E2E_ERR_INVALID_ARG);
  EXPECT_TRUE(error_has("epochs must be 1..100000")) << e2e_last_error();
  p.epochs = 1;
  p.batch_size = -3;
  EXPECT_EQ(e2e_train_run(&p, &r), E2E_ERR_INVALID_ARG);
  EXPECT_TRUE(error_has("batch size")) << e2e_last_error();
  p.batch_size = 32;
  p.model = "conv 3 3x3\n";
  EXPECT_EQ(e2e_train_run(&p, &r), E2E_ERR_FORMAT);
  EXPECT_TRUE(error_has("line")) << e2e_last_error();
  p.model = "cnn";
  p.struct_size = sizeof(p) + 8;
  EXPECT_EQ(e2e_train_run(&p, &r), E2E_ERR_ABI_MISMATCH);
  p.struct_size = sizeof(p);
  r.struct_size = 0;
  EXPECT_EQ(e2e_train_run(&p, &r), E2E_ERR_INVALID_ARG);
}

TEST(TrainApi, AMissingSetIsAnIoErrorNamingIt) {
  const std::string dir = temp_dir("noset");
  e2e_train_params_t p;
  e2e_train_default_params(&p);
  p.set_dir = dir.c_str();
  const std::string run = dir + "/run";
  p.out = run.c_str();
  e2e_train_result_t r;
  r.struct_size = sizeof(r);
  EXPECT_EQ(e2e_train_run(&p, &r), E2E_ERR_IO);
  EXPECT_TRUE(error_has("set.json")) << e2e_last_error();
  EXPECT_FALSE(fs::exists(run + "/train.json"));
}

TEST(TrainApi, TestLossOnBadFiles) {
  const std::string dir = temp_dir("files");
  e2e_test_loss_result_t r;
  r.struct_size = sizeof(r);
  EXPECT_EQ(e2e_test_loss_run(nullptr, dir.c_str(), nullptr, &r), E2E_ERR_INVALID_ARG);
  EXPECT_EQ(e2e_test_loss_run("x.e2e", nullptr, nullptr, &r), E2E_ERR_INVALID_ARG);
  EXPECT_EQ(e2e_test_loss_run("x.e2e", dir.c_str(), nullptr, nullptr), E2E_ERR_INVALID_ARG);

  const std::string missing = dir + "/missing.e2e";
  EXPECT_EQ(e2e_test_loss_run(missing.c_str(), dir.c_str(), nullptr, &r), E2E_ERR_IO);
  EXPECT_TRUE(error_has("missing.e2e")) << e2e_last_error();

  const std::string corrupt = dir + "/corrupt.e2e";
  std::ofstream(corrupt) << "E2EMODEL but not a checkpoint";
  EXPECT_EQ(e2e_test_loss_run(corrupt.c_str(), dir.c_str(), nullptr, &r), E2E_ERR_FORMAT);

  e2e_model_t* m = nullptr;
  ASSERT_EQ(e2e_model_create("cnn", nullptr, &m), E2E_OK);
  const std::string good = dir + "/good.e2e";
  ASSERT_EQ(e2e_model_save(m, good.c_str()), E2E_OK);
  e2e_model_destroy(m);
  EXPECT_EQ(e2e_test_loss_run(good.c_str(), dir.c_str(), nullptr, &r), E2E_ERR_IO);
  EXPECT_TRUE(error_has("set.json")) << e2e_last_error();

  e2e_test_loss_params_t p;
  e2e_test_loss_default_params(&p);
  p.split = "test";
  EXPECT_EQ(e2e_test_loss_run(good.c_str(), dir.c_str(), &p, &r), E2E_ERR_INVALID_ARG);
  EXPECT_TRUE(error_has("split must be all, train or val")) << e2e_last_error();
  p.split = "val";
  p.struct_size = sizeof(p) + 4;
  EXPECT_EQ(e2e_test_loss_run(good.c_str(), dir.c_str(), &p, &r), E2E_ERR_ABI_MISMATCH);
}

}  // namespace
