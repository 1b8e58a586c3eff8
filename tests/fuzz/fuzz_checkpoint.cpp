// libFuzzer target: any byte string as a model checkpoint (.e2e, what e2e_model_load and
// `./e2e evaluate --agent RUN/best.e2e` read): decode_checkpoint builds a model from the file's
// spec and fills it; load_checkpoint_into (resuming training) reads the bytes, from a temporary
// file, into a fixed model of the seeds' spec. A checkpoint ends in the CRC-32 of what precedes
// it, which the fuzzer cannot forge: each input is read as it is and "sealed" (its last 4 bytes
// replaced by the right CRC), so that mutations reach the spec and the tensors. What decodes
// must encode and decode again to the same bytes. The only acceptable failure is e2e::Error;
// anything else (a crash, a sanitizer report, another exception, an allocation past
// libFuzzer's limit, a hang) is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "core/base/checksum.hpp"
#include "core/base/error.hpp"
#include "core/nn/io/checkpoint.hpp"
#include "tests/fuzz/nn_fuzz_models.hpp"

namespace {

namespace fs = std::filesystem;

e2e::nn::ModelOptions options() {
  e2e::nn::ModelOptions o;
  o.threads = 1;
  return o;
}

// One file per process (libFuzzer's -fork/-jobs run several), removed at exit.
struct Scratch {
  fs::path file =
      fs::temp_directory_path() / ("e2e-fuzz-checkpoint-" + std::to_string(getpid()) + ".e2e");
  ~Scratch() {
    std::error_code ec;
    fs::remove(file, ec);
  }
};

void decode(std::string_view bytes) {
  try {
    const auto model = e2e::nn::decode_checkpoint(bytes, "fuzz.e2e", options());
    const std::string again = e2e::nn::encode_checkpoint(*model);
    const auto twice = e2e::nn::decode_checkpoint(again, "again.e2e", options());
    if (e2e::nn::encode_checkpoint(*twice) != again) std::abort();  // not a stable round trip
  } catch (const e2e::Error&) {
  }
}

// `bytes` with its last 4 bytes replaced by the CRC-32 of the others (little-endian).
std::string sealed(std::string_view bytes) {
  std::string out(bytes.substr(0, bytes.size() - 4));
  const std::uint32_t crc = e2e::crc32(out);
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((crc >> (8 * i)) & 0xFFu));
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Scratch scratch;
  static e2e::nn::Model fixed(e2e::nn::parse_model_spec(e2e_fuzz::kTinyLstm), options());
  const std::string_view raw(reinterpret_cast<const char*>(data), size);
  decode(raw);
  if (size < 4) return 0;
  const std::string bytes = sealed(raw);
  if (bytes != raw) decode(bytes);
  {
    std::ofstream out(scratch.file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  try {
    e2e::nn::load_checkpoint_into(fixed, scratch.file.string());
  } catch (const e2e::Error&) {
  }
  return 0;
}
