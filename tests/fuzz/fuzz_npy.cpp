// libFuzzer target: any byte string through the .npy reader (weights imported from NumPy). The
// only acceptable failure is e2e::Error; a crash, a sanitizer report, another exception (such as
// std::length_error from a huge allocation) or a hang is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/base/error.hpp"
#include "core/nn/io/npy_format.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    e2e::nn::decode_npy(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.npy");
  } catch (const e2e::Error&) {
  }
  return 0;
}
