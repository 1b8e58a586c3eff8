#pragma once
// The subset of the zip format that .npz files use: stored (uncompressed) entries, as written
// by numpy.savez. Compressed entries (numpy.savez_compressed) are refused with a message.
#include <string>
#include <string_view>
#include <vector>

namespace e2e::nn {

struct ZipEntry {
  std::string name;
  std::string data;
};

std::string encode_zip(const std::vector<ZipEntry>& entries);
// Error(kFormat) naming `source` for a damaged archive, a compressed entry or a CRC mismatch.
std::vector<ZipEntry> decode_zip(std::string_view bytes, const std::string& source);

}  // namespace e2e::nn
