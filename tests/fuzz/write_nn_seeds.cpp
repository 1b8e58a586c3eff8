// Writes the seed corpora of fuzz_checkpoint and fuzz_npz_weights with the project's writers:
//   write_nn_seeds CORPUS_DIR      (tests/fuzz/corpus; makes CORPUS_DIR/checkpoint, /npz_weights)
// Deterministic: the models' weights come from fixed seeds, and one is trained a step so that its
// Adam moments and step count are not zero.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/error.hpp"
#include "core/nn/io/checkpoint.hpp"
#include "core/nn/io/npz_weights.hpp"
#include "core/nn/io/zip_store.hpp"
#include "core/nn/model/model.hpp"
#include "tests/fuzz/nn_fuzz_models.hpp"

namespace {

namespace fs = std::filesystem;
using e2e::nn::Model;

std::unique_ptr<Model> make(std::string_view text, std::uint64_t seed) {
  e2e::nn::ModelOptions o;
  o.seed = seed;
  o.threads = 1;
  return std::make_unique<Model>(e2e::nn::parse_model_spec(text), o);
}

// One Adam step on a batch of two samples of mid-grey images and fixed measurements.
void train_once(Model& m) {
  const int n = 2;
  std::vector<std::uint8_t> images(n * m.image_bytes_per_sample(), 128);
  std::vector<float> features(n * m.features_per_sample(), 0.5f);
  std::vector<float> targets(static_cast<std::size_t>(n * m.outputs()), 0.25f);
  e2e::nn::BatchView b;
  b.samples = n;
  b.images = images.data();
  b.image_bytes = images.size();
  b.features = features.data();
  b.feature_count = features.size();
  m.train_step(b, targets.data(), targets.size());
}

void write(const fs::path& path, const std::string& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) e2e::fail(e2e::ErrorCode::kIo, path.string() + ": cannot write");
  std::printf("%s: %zu bytes\n", path.string().c_str(), bytes.size());
}

// An .npz's entries in fuzz_npz_weights's framed form: name, newline, .npy bytes, joined by
// the line "--npy--".
std::string framed(const std::string& npz) {
  std::string out;
  for (const e2e::nn::ZipEntry& e : e2e::nn::decode_zip(npz, "seed.npz"))
    out += (out.empty() ? "" : "\n--npy--\n") + e.name + "\n" + e.data;
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: write_nn_seeds CORPUS_DIR (tests/fuzz/corpus)\n");
    return 64;
  }
  try {
    const fs::path corpus = argv[1];
    auto cnn = make(e2e_fuzz::kTinyCnn, 7);
    auto lstm = make(e2e_fuzz::kTinyLstm, 11);
    write(corpus / "checkpoint" / "tiny_cnn.e2e", e2e::nn::encode_checkpoint(*cnn));
    write(corpus / "checkpoint" / "tiny_lstm.e2e", e2e::nn::encode_checkpoint(*lstm));
    train_once(*lstm);
    write(corpus / "checkpoint" / "tiny_lstm_trained.e2e", e2e::nn::encode_checkpoint(*lstm));
    write(corpus / "npz_weights" / "tiny_lstm.npz", e2e::nn::encode_npz_weights(*lstm));
    write(corpus / "npz_weights" / "tiny_lstm.entries", framed(e2e::nn::encode_npz_weights(*lstm)));
    auto other = make(e2e_fuzz::kTinyLstm, 12);
    write(corpus / "npz_weights" / "tiny_lstm_seed12.npz", e2e::nn::encode_npz_weights(*other));
  } catch (const e2e::Error& e) {
    std::fprintf(stderr, "write_nn_seeds: %s\n", e.what());
    return 1;
  }
  return 0;
}
