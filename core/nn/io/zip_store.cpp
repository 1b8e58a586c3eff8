#include "core/nn/io/zip_store.hpp"

#include <limits>

#include <libdeflate.h>

#include "core/base/checksum.hpp"
#include "core/base/error.hpp"
#include "core/nn/io/byte_io.hpp"

namespace e2e::nn {
namespace {

constexpr std::uint32_t kLocalSig = 0x04034b50, kCentralSig = 0x02014b50, kEndSig = 0x06054b50;
constexpr std::uint16_t kVersion = 20;                       // 2.0: stored entries, no zip64
constexpr std::uint16_t kStored = 0, kDeflated = 8;          // compression methods
constexpr std::uint16_t kDosDate = (0 << 9) | (1 << 5) | 1;  // 1980-01-01: reproducible bytes

// A deflated entry's bytes, which must inflate to exactly `size` bytes (libdeflate).
std::string inflate_entry(std::string_view packed, std::size_t size, const std::string& source,
                          const std::string& name) {
  struct Decompressor {
    libdeflate_decompressor* d = libdeflate_alloc_decompressor();
    ~Decompressor() {
      if (d) libdeflate_free_decompressor(d);
    }
  } inflater;
  if (inflater.d == nullptr) fail(ErrorCode::kOutOfMemory, "zip: cannot make a decompressor");
  // DEFLATE expands at most about 1032 to 1 (a 258-byte match per 2 bits); a recorded size past
  // that cannot be right, and trusting it would allocate up to 4 GiB (16 EiB with zip64) for a
  // few damaged bytes.
  constexpr std::size_t kMaxRatio = 1032, kSlack = 1024;
  if (size > kSlack && (size - kSlack) / kMaxRatio > packed.size())
    fail(ErrorCode::kFormat, source + ": entry '" + name + "' records " + std::to_string(size) +
                                 " bytes from " + std::to_string(packed.size()) +
                                 " deflated ones, more than DEFLATE can give: the archive is "
                                 "corrupt");
  std::string out(size, '\0');
  std::size_t got = 0;
  const libdeflate_result r = libdeflate_deflate_decompress(
      inflater.d, packed.data(), packed.size(), out.data(), out.size(), &got);
  if (r != LIBDEFLATE_SUCCESS || got != size)
    fail(ErrorCode::kFormat, source + ": entry '" + name +
                                 "' does not inflate to its recorded size: the archive is corrupt");
  return out;
}

}  // namespace

std::string encode_zip(const std::vector<ZipEntry>& entries) {
  ByteWriter w, central;
  for (const ZipEntry& e : entries) {
    if (e.data.size() > std::numeric_limits<std::uint32_t>::max() - 1024)
      fail(ErrorCode::kInvalidArg, "zip entry '" + e.name + "' is larger than 4 GiB");
    const std::uint32_t crc = crc32(e.data);
    const auto size = static_cast<std::uint32_t>(e.data.size());
    const auto offset = static_cast<std::uint32_t>(w.size());
    const auto name_len = static_cast<std::uint16_t>(e.name.size());
    w.u32(kLocalSig);
    for (std::uint16_t v :
         {kVersion, std::uint16_t{0}, std::uint16_t{0}, std::uint16_t{0}, kDosDate})
      w.u16(v);
    w.u32(crc);
    w.u32(size);
    w.u32(size);
    w.u16(name_len);
    w.u16(0);
    w.bytes(e.name);
    w.bytes(e.data);
    central.u32(kCentralSig);
    for (std::uint16_t v :
         {kVersion, kVersion, std::uint16_t{0}, std::uint16_t{0}, std::uint16_t{0}, kDosDate})
      central.u16(v);
    central.u32(crc);
    central.u32(size);
    central.u32(size);
    for (std::uint16_t v :
         {name_len, std::uint16_t{0}, std::uint16_t{0}, std::uint16_t{0}, std::uint16_t{0}})
      central.u16(v);
    central.u32(0);
    central.u32(offset);
    central.bytes(e.name);
  }
  const auto cd_offset = static_cast<std::uint32_t>(w.size());
  const auto cd_size = static_cast<std::uint32_t>(central.size());
  w.bytes(central.data());
  w.u32(kEndSig);
  w.u16(0);
  w.u16(0);
  w.u16(static_cast<std::uint16_t>(entries.size()));
  w.u16(static_cast<std::uint16_t>(entries.size()));
  w.u32(cd_size);
  w.u32(cd_offset);
  w.u16(0);
  return std::move(w.data());
}

std::vector<ZipEntry> decode_zip(std::string_view bytes, const std::string& source) {
  // The end record is the last 22 bytes unless the archive has a comment (up to 64 KiB).
  std::size_t end = std::string_view::npos;
  if (bytes.size() >= 22) {
    const std::size_t lowest = bytes.size() > 22 + 65535 ? bytes.size() - 22 - 65535 : 0;
    for (std::size_t at = bytes.size() - 22 + 1; at-- > lowest;) {
      if (bytes.substr(at, 4) == std::string_view("PK\x05\x06", 4)) {
        end = at;
        break;
      }
    }
  }
  if (end == std::string_view::npos)
    fail(ErrorCode::kFormat, source +
                                 ": not a zip archive (.npz): no end-of-archive record "
                                 "(truncated?)");
  ByteReader r(bytes, source);
  r.seek(end + 10);
  const std::uint16_t count = r.u16("the entry count");
  r.u32("the directory size");
  const std::uint32_t cd_offset = r.u32("the directory offset");
  r.seek(cd_offset);
  std::vector<ZipEntry> out;
  for (std::uint16_t i = 0; i < count; ++i) {
    if (r.u32("a directory entry") != kCentralSig)
      fail(ErrorCode::kFormat, source + ": damaged zip directory at entry " + std::to_string(i));
    r.u16("version");
    r.u16("version");
    const std::uint16_t flags = r.u16("flags");
    const std::uint16_t method = r.u16("method");
    r.u16("time");
    r.u16("date");
    const std::uint32_t crc = r.u32("crc");
    std::uint64_t packed = r.u32("compressed size");
    std::uint64_t size = r.u32("size");
    const std::uint16_t name_len = r.u16("name length");
    const std::uint16_t extra_len = r.u16("extra length");
    const std::uint16_t comment_len = r.u16("comment length");
    r.u16("disk");
    r.u16("attributes");
    r.u32("attributes");
    std::uint64_t offset = r.u32("entry offset");
    ZipEntry e;
    e.name = std::string(r.bytes(name_len, "an entry name"));
    ByteReader extra(r.bytes(extra_len, "entry extras"), source);
    r.bytes(comment_len, "an entry comment");
    // Zip64 sizes and offset replace the 32-bit fields that hold 0xFFFFFFFF.
    while (extra.remaining() >= 4) {
      const std::uint16_t id = extra.u16("extra id"), len = extra.u16("extra length");
      if (id != 0x0001) {
        extra.bytes(len, "extra field");
        continue;
      }
      // Only the fields that hold 0xFFFFFFFF are there, in this order.
      if (size == 0xFFFFFFFFu) size = extra.u64("zip64 size");
      if (packed == 0xFFFFFFFFu) packed = extra.u64("zip64 compressed size");
      if (offset == 0xFFFFFFFFu) offset = extra.u64("zip64 offset");
      break;
    }
    if (method != kStored && method != kDeflated)
      fail(ErrorCode::kFormat, source + ": entry '" + e.name + "' uses compression method " +
                                   std::to_string(method) +
                                   "; only stored (numpy.savez) and deflated "
                                   "(numpy.savez_compressed) entries are read");
    if (flags & 1u) fail(ErrorCode::kFormat, source + ": entry '" + e.name + "' is encrypted");
    const std::size_t resume = r.offset();
    r.seek(static_cast<std::size_t>(offset));
    if (r.u32("a local header") != kLocalSig)
      fail(ErrorCode::kFormat, source + ": entry '" + e.name + "' has no local header");
    r.seek(static_cast<std::size_t>(offset) + 26);
    const std::uint16_t local_name = r.u16("name length"), local_extra = r.u16("extra length");
    r.bytes(local_name + static_cast<std::size_t>(local_extra), "an entry header");
    const std::string_view stored = r.bytes(
        static_cast<std::size_t>(method == kStored ? size : packed), "entry '" + e.name + "'");
    if (method == kStored) {
      e.data = std::string(stored);
    } else {
      e.data = inflate_entry(stored, static_cast<std::size_t>(size), source, e.name);
    }
    if (crc32(e.data) != crc)
      fail(ErrorCode::kFormat, source + ": entry '" + e.name +
                                   "' fails its CRC: the archive is "
                                   "corrupt");
    r.seek(resume);
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace e2e::nn
