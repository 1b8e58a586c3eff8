// libFuzzer target: any byte string as a model's weights in NumPy's .npz (import_npz, what
// e2e_model_import_npz and a PyTorch state_dict saved with np.savez give), read into a fixed
// small CNN-LSTM (nn_fuzz_models.hpp: conv, dense and lstm weights in PyTorch's layouts, the
// LSTM's two biases summed). On failure the model must be unchanged; what reads must export and
// read back to the same weights. The only acceptable failure is e2e::Error; anything else is a bug.
//
// Each zip entry carries a CRC-32 that the fuzzer cannot forge, so an input that is not a zip
// (no "PK" at its start) is read as the entries themselves, zipped by encode_zip before import:
// entries separated by the line "--npy--", each its name, a newline, then the .npy bytes
// (write_nn_seeds writes the seeds in both forms). The zip layer itself is fuzz_zip's.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/error.hpp"
#include "core/nn/io/npz_weights.hpp"
#include "core/nn/io/zip_store.hpp"
#include "tests/fuzz/nn_fuzz_models.hpp"

namespace {

e2e::nn::ModelOptions options() {
  e2e::nn::ModelOptions o;
  o.threads = 1;
  return o;
}

std::vector<float> weights(const e2e::nn::Model& m) {
  const auto& p = m.parameters();
  return {p.values(), p.values() + p.count()};
}

constexpr std::string_view kEntrySeparator = "\n--npy--\n";

// The entries of a framed input (see above), zipped.
std::string zipped_entries(std::string_view input) {
  std::vector<e2e::nn::ZipEntry> entries;
  while (true) {
    const std::size_t end = input.find(kEntrySeparator);
    const std::string_view entry = input.substr(0, end);
    const std::size_t newline = entry.find('\n');
    if (newline != std::string_view::npos)
      entries.push_back(
          {std::string(entry.substr(0, newline)), std::string(entry.substr(newline + 1))});
    if (end == std::string_view::npos) break;
    input.remove_prefix(end + kEntrySeparator.size());
  }
  return e2e::nn::encode_zip(entries);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static e2e::nn::Model model(e2e::nn::parse_model_spec(e2e_fuzz::kTinyLstm), options());
  const std::vector<float> before = weights(model);
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const bool zip = input.substr(0, 2) == "PK";
  std::string framed;
  try {
    if (!zip) framed = zipped_entries(input);
    e2e::nn::decode_npz_weights(model, zip ? input : std::string_view(framed), "fuzz.npz");
  } catch (const e2e::Error&) {
    if (weights(model) != before) std::abort();  // a failed import changed the model
    return 0;
  }
  // Read: the same weights must survive an export and an import (NaN cannot be read).
  const std::vector<float> read = weights(model);
  e2e::nn::decode_npz_weights(model, e2e::nn::encode_npz_weights(model), "again.npz");
  if (weights(model) != read) std::abort();
  return 0;
}
