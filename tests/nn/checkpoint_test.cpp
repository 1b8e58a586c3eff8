// Checkpoints: a faithful round trip, and each kind of bad file rejected with a message that
// says which kind it is.
#include "core/nn/io/checkpoint.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "core/base/checksum.hpp"
#include "core/base/error.hpp"
#include "core/base/file_read.hpp"
#include "tests/nn/model_test_support.hpp"
#include "tests/nn/tiny_models.hpp"

namespace e2e::nn {
namespace {

using testing::kTinyCnn;
using testing::kTinyLstm;
using testing::make_inputs;
using testing::values_of;

class CheckpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("e2e_nn_ckpt_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // A tiny model trained for a few steps, so weights and Adam state are not the initial ones.
  std::unique_ptr<Model> trained(const std::string& spec) {
    ModelOptions o;
    o.threads = 2;
    o.seed = 5;
    auto m = std::make_unique<Model>(resolve_model_spec(spec), o);
    const auto in = make_inputs(*m, 4, 1);
    std::vector<float> t(4 * 3, 0.25f);
    for (int s = 0; s < 3; ++s) m->train_step(in.view(), t.data(), t.size());
    return m;
  }

  // The error message of loading `bytes` as a checkpoint.
  std::string load_error(const std::string& bytes) {
    const std::string p = path("bad.e2e");
    {
      std::FILE* f = std::fopen(p.c_str(), "wb");
      std::fwrite(bytes.data(), 1, bytes.size(), f);
      std::fclose(f);
    }
    try {
      load_checkpoint(p, ModelOptions{});
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kFormat) << e.what();
      return e.what();
    }
    ADD_FAILURE() << "loading did not fail";
    return "";
  }

  std::filesystem::path dir_;
};

TEST_F(CheckpointTest, RoundTripRestoresWeightsOptimiserAndSeed) {
  for (const std::string& spec : {kTinyCnn, kTinyLstm}) {
    auto m = trained(spec);
    save_checkpoint(*m, path("m.e2e"));
    ModelOptions o;
    o.threads = 2;
    auto loaded = load_checkpoint(path("m.e2e"), o);
    EXPECT_EQ(loaded->spec(), m->spec());
    EXPECT_EQ(loaded->options().seed, 5u);
    EXPECT_EQ(loaded->optimizer().steps(), 3u);
    EXPECT_EQ(values_of(*loaded), values_of(*m));
    // Training on from the file and from memory stays bit-identical (moments restored).
    const auto in = make_inputs(*m, 4, 2);
    std::vector<float> t(12, -0.5f);
    m->train_step(in.view(), t.data(), t.size());
    loaded->train_step(in.view(), t.data(), t.size());
    EXPECT_EQ(values_of(*loaded), values_of(*m));
  }
}

TEST_F(CheckpointTest, LoadIntoAnExistingModel) {
  auto m = trained(kTinyCnn);
  save_checkpoint(*m, path("m.e2e"));
  Model fresh(resolve_model_spec(kTinyCnn), ModelOptions{});
  load_checkpoint_into(fresh, path("m.e2e"));
  EXPECT_EQ(values_of(fresh), values_of(*m));
  Model other(resolve_model_spec(kTinyLstm), ModelOptions{});
  const std::vector<float> before = values_of(other);
  try {
    load_checkpoint_into(other, path("m.e2e"));
    FAIL() << "a checkpoint of another spec was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("mismatched"), std::string::npos) << e.what();
  }
  EXPECT_EQ(values_of(other), before);
}

TEST_F(CheckpointTest, CorruptFileFailsItsChecksum) {
  std::string bytes = encode_checkpoint(*trained(kTinyCnn));
  bytes[bytes.size() / 2] ^= 0x10;
  const std::string msg = load_error(bytes);
  EXPECT_NE(msg.find("corrupt"), std::string::npos) << msg;
  EXPECT_NE(msg.find("checksum"), std::string::npos) << msg;
}

TEST_F(CheckpointTest, TruncatedFileSaysTruncated) {
  const std::string bytes = encode_checkpoint(*trained(kTinyCnn));
  for (std::size_t keep : {std::size_t{3}, std::size_t{14}, std::size_t{40}, bytes.size() / 3,
                           bytes.size() - 9, bytes.size() - 1}) {
    const std::string msg = load_error(bytes.substr(0, keep));
    EXPECT_NE(msg.find("truncated"), std::string::npos) << keep << ": " << msg;
  }
}

TEST_F(CheckpointTest, WrongMagicAndVersion) {
  std::string bytes = encode_checkpoint(*trained(kTinyCnn));
  std::string magic = bytes;
  magic[0] = 'X';
  EXPECT_NE(load_error(magic).find("not an e2edrive model checkpoint"), std::string::npos);
  std::string version = bytes;
  version[8] = 99;
  EXPECT_NE(load_error(version).find("version 99 is not supported"), std::string::npos);
}

// A well-formed file (valid checksum) whose tensors do not fit its own spec.
TEST_F(CheckpointTest, MismatchedTensorsAreNamed) {
  std::string bytes = encode_checkpoint(*trained(kTinyCnn));
  const std::string from = "conv 4 3x3 stride=2 relu", to = "conv 5 3x3 stride=2 relu";
  const std::size_t at = bytes.find(from);
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at, from.size(), to);
  const std::uint32_t crc = crc32(std::string_view(bytes).substr(0, bytes.size() - 4));
  std::memcpy(bytes.data() + bytes.size() - 4, &crc, 4);
  const std::string msg = load_error(bytes);
  EXPECT_NE(msg.find("mismatched"), std::string::npos) << msg;
  EXPECT_NE(msg.find("conv1.weight"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[5, 3, 3, 3]"), std::string::npos) << msg;
}

TEST_F(CheckpointTest, MissingFileIsAnIoError) {
  try {
    load_checkpoint(path("absent.e2e"), ModelOptions{});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kIo);
    EXPECT_NE(std::string(e.what()).find("absent.e2e"), std::string::npos);
  }
}

TEST_F(CheckpointTest, SaveIntoAMissingFolderFailsCleanly) {
  auto m = trained(kTinyCnn);
  EXPECT_THROW(save_checkpoint(*m, path("no/such/dir/m.e2e")), Error);
}

}  // namespace
}  // namespace e2e::nn
