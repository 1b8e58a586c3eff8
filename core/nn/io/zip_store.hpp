#pragma once
// The subset of the zip format that .npz files use. Written: stored (uncompressed) entries, as
// numpy.savez writes them. Read: stored entries and deflated ones (numpy.savez_compressed),
// inflated by libdeflate; zip64 sizes and offsets.
#include <string>
#include <string_view>
#include <vector>

namespace e2e::nn {

struct ZipEntry {
  std::string name;
  std::string data;
};

std::string encode_zip(const std::vector<ZipEntry>& entries);
// Error(kFormat) naming `source` for a damaged archive, another compression method, an
// encrypted entry or a CRC mismatch.
std::vector<ZipEntry> decode_zip(std::string_view bytes, const std::string& source);

}  // namespace e2e::nn
