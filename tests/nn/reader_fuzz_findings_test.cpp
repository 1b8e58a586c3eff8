// Inputs the libFuzzer targets (tests/fuzz) found that broke the .npy and zip readers; each must
// now be a clean Error(kFormat), or read correctly where the input is valid.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "core/base/error.hpp"
#include "core/nn/io/byte_io.hpp"
#include "core/nn/io/npy_format.hpp"
#include "core/nn/io/zip_store.hpp"

namespace e2e::nn {
namespace {

// A version 1.0 .npy header for float32 data of `shape` (a Python tuple's text), padded to 64.
std::string npy_header(const std::string& shape) {
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': " + shape + ", }";
  header.append((64 - (10 + header.size() + 1) % 64) % 64, ' ');
  header += '\n';
  ByteWriter w;
  w.bytes(std::string_view("\x93NUMPY\x01\x00", 8));
  w.u16(static_cast<std::uint16_t>(header.size()));
  w.bytes(header);
  return std::move(w.data());
}

// fuzz_npy: an empty array (numpy.save(np.zeros((0, 3)))) was copied with memcpy from a null
// pointer, which UBSan reports (undefined even for 0 bytes).
TEST(ReaderFuzzFindings, AnEmptyNpyArrayReads) {
  const NpyArray a = decode_npy(npy_header("(0, 3)"), "empty.npy");
  EXPECT_EQ(a.shape, (std::vector<int>{0, 3}));
  EXPECT_TRUE(a.data.empty());
}

// A shape whose element count overflows 64 bits (2^30 * 2^30 * 16 = 2^64) wrapped to 0 and was
// read as an empty array of that shape.
TEST(ReaderFuzzFindings, AnNpyShapeThatOverflowsIsAFormatError) {
  try {
    decode_npy(npy_header("(1073741824, 1073741824, 16)"), "huge.npy");
    FAIL() << "an overflowing shape was read";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kFormat);
    EXPECT_NE(std::string(e.what()).find("huge.npy"), std::string::npos) << e.what();
  }
}

// One deflated entry whose zip64 extra field records `size` bytes for a 2-byte stream.
std::string zip64_claiming(std::uint64_t size) {
  const std::string name = "x.npy", stream("\x03\x00", 2);  // deflate of nothing
  ByteWriter w;
  w.u32(0x04034b50);
  for (std::uint16_t v : {20, 0, 8, 0, 0}) w.u16(v);  // version, flags, deflated, time, date
  w.u32(0);                                           // crc of nothing
  w.u32(static_cast<std::uint32_t>(stream.size()));
  w.u32(0xFFFFFFFFu);
  w.u16(static_cast<std::uint16_t>(name.size()));
  w.u16(0);
  w.bytes(name);
  w.bytes(stream);
  const auto cd_offset = static_cast<std::uint32_t>(w.size());
  w.u32(0x02014b50);
  for (std::uint16_t v : {45, 45, 0, 8, 0, 0}) w.u16(v);
  w.u32(0);
  w.u32(static_cast<std::uint32_t>(stream.size()));
  w.u32(0xFFFFFFFFu);  // the size is in the zip64 extra field
  w.u16(static_cast<std::uint16_t>(name.size()));
  w.u16(12);                                   // extra length
  for (std::uint16_t v : {0, 0, 0}) w.u16(v);  // comment length, disk, internal attributes
  w.u32(0);                                    // external attributes
  w.u32(0);                                    // local header offset
  w.bytes(name);
  w.u16(0x0001);
  w.u16(8);
  w.u64(size);
  const auto cd_size = static_cast<std::uint32_t>(w.size() - cd_offset);
  w.u32(0x06054b50);
  for (std::uint16_t v : {0, 0, 1, 1}) w.u16(v);
  w.u32(cd_size);
  w.u32(cd_offset);
  w.u16(0);
  return std::move(w.data());
}

// fuzz_zip: the recorded size of a deflated entry was allocated before inflating, so a few bytes
// could ask for 4 GiB (libFuzzer's out-of-memory) or, with zip64, throw std::length_error.
TEST(ReaderFuzzFindings, AnImpossibleInflatedSizeIsAFormatError) {
  try {
    decode_zip(zip64_claiming(std::uint64_t{1} << 62), "bomb.npz");
    FAIL() << "an entry claiming 2^62 bytes was read";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kFormat);
    EXPECT_NE(std::string(e.what()).find("more than DEFLATE can give"), std::string::npos)
        << e.what();
  }
}

TEST(ReaderFuzzFindings, AZip64DeflatedEntryOfItsTrueSizeStillReads) {
  const std::vector<ZipEntry> entries = decode_zip(zip64_claiming(0), "ok.npz");
  ASSERT_EQ(entries.size(), 1u);
  EXPECT_EQ(entries[0].name, "x.npy");
  EXPECT_TRUE(entries[0].data.empty());
}

}  // namespace
}  // namespace e2e::nn
