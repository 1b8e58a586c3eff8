#include "core/nn/io/npy_format.hpp"

#include <cstring>

#include "core/base/error.hpp"
#include "core/nn/io/byte_io.hpp"

namespace e2e::nn {
namespace {

constexpr std::string_view kMagic = "\x93NUMPY";

// The value after 'key': in NumPy's header dict.
std::string_view dict_value(std::string_view header, std::string_view key, const std::string& src) {
  std::string quoted(1, '\'');
  quoted.append(key);
  quoted.push_back('\'');
  const auto at = header.find(quoted);
  if (at == std::string_view::npos)
    fail(ErrorCode::kFormat, src + ": the .npy header has no " + quoted);
  auto colon = header.find(':', at + quoted.size());
  if (colon == std::string_view::npos) fail(ErrorCode::kFormat, src + ": bad .npy header");
  std::string_view rest = header.substr(colon + 1);
  while (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
  return rest;
}

std::vector<int> parse_shape(std::string_view v, const std::string& src) {
  if (v.empty() || v.front() != '(') fail(ErrorCode::kFormat, src + ": bad .npy shape");
  const auto close = v.find(')');
  if (close == std::string_view::npos) fail(ErrorCode::kFormat, src + ": bad .npy shape");
  std::vector<int> shape;
  long cur = -1;
  for (char c : v.substr(1, close - 1)) {
    if (c >= '0' && c <= '9') {
      cur = (cur < 0 ? 0 : cur) * 10 + (c - '0');
      if (cur > (1L << 30)) fail(ErrorCode::kFormat, src + ": implausible .npy dimension");
    } else if (c == ',') {
      if (cur >= 0) shape.push_back(static_cast<int>(cur));
      cur = -1;
    } else if (c != ' ' && c != 'L') {
      fail(ErrorCode::kFormat, src + ": bad .npy shape");
    }
  }
  if (cur >= 0) shape.push_back(static_cast<int>(cur));
  return shape;
}

}  // namespace

std::string encode_npy(const std::vector<int>& shape, const float* data) {
  // A Python tuple: "()", "(3,)", "(3, 4)".
  std::string dims;
  std::size_t count = 1;
  for (std::size_t a = 0; a < shape.size(); ++a) {
    if (a > 0) dims += ", ";
    dims += std::to_string(shape[a]);
    count *= static_cast<std::size_t>(shape[a]);
  }
  if (shape.size() == 1) dims += ",";
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + dims + "), }";
  // Magic (6) + version (2) + length (2) + header, padded with spaces to a multiple of 64.
  const std::size_t unpadded = 10 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header += '\n';
  ByteWriter w;
  w.bytes(kMagic);
  w.bytes(std::string_view("\x01\x00", 2));
  w.u16(static_cast<std::uint16_t>(header.size()));
  w.bytes(header);
  w.floats(data, count);
  return std::move(w.data());
}

NpyArray decode_npy(std::string_view bytes, const std::string& source) {
  ByteReader r(bytes, source);
  if (r.bytes(6, "the .npy magic") != kMagic)
    fail(ErrorCode::kFormat, source + ": not a .npy array (bad magic)");
  const std::string_view version = r.bytes(2, "the .npy version");
  const int major = static_cast<unsigned char>(version[0]);
  if (major < 1 || major > 3)
    fail(ErrorCode::kFormat, source + ": .npy version " + std::to_string(major) + " is unknown");
  const std::size_t header_len =
      major == 1 ? r.u16("the .npy header length") : r.u32("the .npy header length");
  const std::string_view header = r.bytes(header_len, "the .npy header");
  const std::string_view descr = dict_value(header, "descr", source);
  const bool f4 = descr.substr(0, 5) == "'<f4'";
  const bool f8 = descr.substr(0, 5) == "'<f8'";
  if (!f4 && !f8)
    fail(ErrorCode::kFormat, source + ": dtype " + std::string(descr.substr(0, descr.find(','))) +
                                 " is not supported (float32 or float64, little-endian)");
  if (dict_value(header, "fortran_order", source).substr(0, 5) != "False")
    fail(ErrorCode::kFormat, source + ": Fortran-ordered arrays are not supported");
  NpyArray a;
  a.shape = parse_shape(dict_value(header, "shape", source), source);
  // The element count is checked against the bytes there are as it grows: a shape whose product
  // overflows would otherwise wrap to a small count that the data seems to match.
  const std::size_t width = f4 ? 4 : 8;
  std::size_t count = 1;
  for (int d : a.shape) {
    if (d != 0 && count > r.remaining() / width / static_cast<std::size_t>(d))
      fail(ErrorCode::kFormat, source + ": the .npy shape needs more data than the " +
                                   std::to_string(r.remaining()) + " bytes there are");
    count *= static_cast<std::size_t>(d);
  }
  if (r.remaining() != count * width)
    fail(ErrorCode::kFormat, source + ": " + std::to_string(r.remaining()) +
                                 " data bytes, its shape needs " + std::to_string(count * width));
  a.data.resize(count);
  const std::string_view payload = r.bytes(count * width, "the .npy data");
  if (count == 0) return a;  // an empty array: memcpy from or to null is undefined, even of 0 bytes
  if (f4) {
    std::memcpy(a.data.data(), payload.data(), count * 4);
  } else {
    for (std::size_t i = 0; i < count; ++i) {
      double v;
      std::memcpy(&v, payload.data() + i * 8, 8);
      a.data[i] = static_cast<float>(v);
    }
  }
  return a;
}

}  // namespace e2e::nn
