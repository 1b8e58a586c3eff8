// .npz export and import: our own archives round-trip, NumPy's are read (numpy.savez and
// savez_compressed), and damaged, incomplete or mismatched archives are refused with a message.
#include "core/nn/io/npz_weights.hpp"

#include <gtest/gtest.h>

#include <set>

#include "core/base/error.hpp"
#include "core/base/file_read.hpp"
#include "core/nn/io/npy_format.hpp"
#include "core/nn/io/zip_store.hpp"
#include "tests/nn/model_test_support.hpp"
#include "tests/nn/tiny_models.hpp"

namespace e2e::nn {
namespace {

using testing::kTinyCnn;
using testing::kTinyLstm;
using testing::values_of;

std::string data_path(const std::string& name) {
  return std::string(E2E_TEST_DATA_DIR) + "/nn/" + name;
}

std::string import_error(Model& m, const std::string& bytes) {
  try {
    decode_npz_weights(m, bytes, "test.npz");
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "import did not fail";
  return "";
}

TEST(NpzWeights, ExportImportRoundTripsBothModels) {
  for (const std::string& spec : {kTinyCnn, kTinyLstm}) {
    ModelOptions a, b;
    a.seed = 1;
    b.seed = 2;
    Model src(resolve_model_spec(spec), a), dst(resolve_model_spec(spec), b);
    ASSERT_NE(values_of(src), values_of(dst));
    decode_npz_weights(dst, encode_npz_weights(src), "round trip");
    EXPECT_EQ(values_of(dst), values_of(src));
  }
}

TEST(NpzWeights, EntriesHavePyTorchNamesAndShapes) {
  Model m(resolve_model_spec(kTinyLstm), ModelOptions{});
  std::set<std::string> names;
  for (const ZipEntry& e : decode_zip(encode_npz_weights(m), "export")) {
    names.insert(e.name);
    const NpyArray a = decode_npy(e.data, e.name);
    if (e.name == "conv1.weight.npy") {
      EXPECT_EQ(a.shape, (std::vector<int>{4, 3, 3, 3}));
    }
    if (e.name == "lstm1.weight_ih.npy") {
      EXPECT_EQ(a.shape, (std::vector<int>{20, 8}));
    }
    if (e.name == "lstm1.bias_hh.npy") {
      for (float v : a.data) EXPECT_EQ(v, 0.0f);
    }
  }
  EXPECT_EQ(names, (std::set<std::string>{
                       "conv1.weight.npy", "conv1.bias.npy", "dense1.weight.npy", "dense1.bias.npy",
                       "lstm1.weight_ih.npy", "lstm1.weight_hh.npy", "lstm1.bias_ih.npy",
                       "lstm1.bias_hh.npy", "dense2.weight.npy", "dense2.bias.npy"}));
}

// tests/data/nn/tiny_cnn_numpy.npz comes from numpy.savez (float32 and float64 arrays).
TEST(NpzWeights, ReadsWhatNumpyWrites) {
  Model m(resolve_model_spec(kTinyCnn), ModelOptions{});
  import_npz(m, data_path("tiny_cnn_numpy.npz"));
  const ParameterSet& p = m.parameters();
  for (std::size_t id = 0; id < p.infos().size(); ++id) {
    const ParameterInfo& info = p.infos()[id];
    std::vector<float> exported(info.size);
    to_export_layout(info, p.value(static_cast<int>(id)), exported.data());
    for (std::size_t i = 0; i < exported.size(); ++i)
      ASSERT_EQ(exported[i], static_cast<float>(static_cast<int>(i % 17) - 8) / 64.0f)
          << info.name << "[" << i << "]";
  }
}

// tiny_cnn_compressed.npz is the same arrays through numpy.savez_compressed (deflated entries).
TEST(NpzWeights, ReadsWhatNumpySavesCompressed) {
  Model plain(resolve_model_spec(kTinyCnn), ModelOptions{});
  import_npz(plain, data_path("tiny_cnn_numpy.npz"));
  Model packed(resolve_model_spec(kTinyCnn), ModelOptions{});
  import_npz(packed, data_path("tiny_cnn_compressed.npz"));
  EXPECT_EQ(values_of(packed), values_of(plain));
}

TEST(NpzWeights, ADamagedDeflatedEntryIsAFormatErrorNamingIt) {
  const std::string bytes = read_file(data_path("tiny_cnn_compressed.npz"));
  const std::vector<ZipEntry> entries = decode_zip(bytes, "packed");
  ASSERT_FALSE(entries.empty());
  // Flip bytes inside the first entry's deflate stream (after its 30-byte local header and name).
  std::string damaged = bytes;
  const std::size_t at = 30 + entries[0].name.size() + 8;
  for (std::size_t i = at; i < at + 16 && i < damaged.size(); ++i)
    damaged[i] = static_cast<char>(~damaged[i]);
  try {
    decode_zip(damaged, "damaged.npz");
    FAIL() << "a damaged stream was read";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kFormat);
    const std::string msg = e.what();
    EXPECT_NE(msg.find("damaged.npz"), std::string::npos) << msg;
    EXPECT_NE(msg.find(entries[0].name), std::string::npos) << msg;
  }
}

TEST(NpzWeights, MissingWrongShapeAndUnknownEntriesAreMismatched) {
  Model m(resolve_model_spec(kTinyCnn), ModelOptions{});
  const std::vector<float> before = values_of(m);
  std::vector<ZipEntry> entries = decode_zip(encode_npz_weights(m), "export");
  auto without = entries;
  without.erase(without.begin() + 2);
  std::string msg = import_error(m, encode_zip(without));
  EXPECT_NE(msg.find("no 'conv2.weight'"), std::string::npos) << msg;
  auto reshaped = entries;
  const std::vector<float> zeros(4 * 3 * 3 * 4);
  reshaped[0].data = encode_npy({4, 3, 3, 4}, zeros.data());
  msg = import_error(m, encode_zip(reshaped));
  EXPECT_NE(msg.find("'conv1.weight' has shape [4, 3, 3, 4], the model needs [4, 3, 3, 3]"),
            std::string::npos)
      << msg;
  auto extra = entries;
  extra.push_back({"conv9.weight.npy", encode_npy({1}, zeros.data())});
  msg = import_error(m, encode_zip(extra));
  EXPECT_NE(msg.find("'conv9.weight' is not a weight of this model"), std::string::npos) << msg;
  EXPECT_EQ(values_of(m), before);
}

TEST(NpzWeights, DamagedArchivesAreFormatErrors) {
  Model m(resolve_model_spec(kTinyCnn), ModelOptions{});
  std::string bytes = encode_npz_weights(m);
  EXPECT_NE(import_error(m, bytes.substr(0, bytes.size() / 2)).find("truncated"),
            std::string::npos);
  bytes[100] ^= 1;
  EXPECT_NE(import_error(m, bytes).find("CRC"), std::string::npos);
  EXPECT_NE(import_error(m, "not a zip at all").find("not a zip"), std::string::npos);
}

}  // namespace
}  // namespace e2e::nn
