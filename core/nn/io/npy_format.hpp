#pragma once
// NumPy's .npy format for one float array: version 1.0 written (little-endian float32, C order),
// versions 1.0 to 3.0 read with float32 or float64 data.
#include <string>
#include <string_view>
#include <vector>

namespace e2e::nn {

struct NpyArray {
  std::vector<int> shape;
  std::vector<float> data;
};

std::string encode_npy(const std::vector<int>& shape, const float* data);
// Error(kFormat) naming `source` for anything else (other dtypes, Fortran order, bad header).
NpyArray decode_npy(std::string_view bytes, const std::string& source);

}  // namespace e2e::nn
