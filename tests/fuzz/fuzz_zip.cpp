// libFuzzer target: any byte string through the zip reader behind .npz import, and every entry it
// yields through the .npy reader, as import_npz reads them (npz_weights.cpp). The only acceptable
// failure is e2e::Error; anything else (a crash, a sanitizer report, another exception, an
// allocation past libFuzzer's limit, a hang) is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/base/error.hpp"
#include "core/nn/io/npy_format.hpp"
#include "core/nn/io/zip_store.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace e2e::nn;
  try {
    for (const ZipEntry& e :
         decode_zip(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.npz")) {
      try {
        decode_npy(e.data, "fuzz.npz/" + e.name);
      } catch (const e2e::Error&) {
      }
    }
  } catch (const e2e::Error&) {
  }
  return 0;
}
