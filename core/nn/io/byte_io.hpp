#pragma once
// Little-endian binary writing and bounds-checked reading for the checkpoint and zip formats.
// A read past the end throws Error(kFormat) naming the file, the offset and what was being read.
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "core/base/error.hpp"

namespace e2e::nn {

static_assert(sizeof(float) == 4, "checkpoints store IEEE binary32");

class ByteWriter {
 public:
  void u16(std::uint16_t v) { put(&v, 2); }
  void u32(std::uint32_t v) { put(&v, 4); }
  void u64(std::uint64_t v) { put(&v, 8); }
  void bytes(std::string_view s) { out_.append(s); }
  void floats(const float* v, std::size_t n) { put(v, n * 4); }
  // u32 length then the bytes.
  void str(std::string_view s) {
    u32(static_cast<std::uint32_t>(s.size()));
    bytes(s);
  }
  std::string& data() { return out_; }
  std::size_t size() const { return out_.size(); }

 private:
  // The engine targets little-endian machines (x86-64, AArch64), so values are copied as they
  // are in memory.
  void put(const void* p, std::size_t n) { out_.append(static_cast<const char*>(p), n); }
  std::string out_;
};

class ByteReader {
 public:
  ByteReader(std::string_view data, std::string source) : data_(data), source_(std::move(source)) {}

  std::uint16_t u16(const char* what) { return get<std::uint16_t>(what); }
  std::uint32_t u32(const char* what) { return get<std::uint32_t>(what); }
  std::uint64_t u64(const char* what) { return get<std::uint64_t>(what); }
  std::string_view bytes(std::size_t n, const std::string& what) {
    need(n, what);
    const std::string_view s = data_.substr(at_, n);
    at_ += n;
    return s;
  }
  void floats(float* out, std::size_t n, const std::string& what) {
    if (n > (data_.size() - at_) / 4) need(data_.size() - at_ + 1, what);
    std::memcpy(out, data_.data() + at_, n * 4);
    at_ += n * 4;
  }
  // u32 length then at most max_len bytes.
  std::string str(const char* what, std::size_t max_len) {
    const std::uint32_t n = u32(what);
    if (n > max_len)
      fail(ErrorCode::kFormat, source_ + ": " + what + " of " + std::to_string(n) +
                                   " bytes at byte " + std::to_string(at_ - 4) +
                                   " is implausible: the file is corrupt");
    return std::string(bytes(n, what));
  }

  std::size_t offset() const { return at_; }
  void seek(std::size_t at) { at_ = at; }
  std::size_t remaining() const { return data_.size() - at_; }
  const std::string& source() const { return source_; }

 private:
  template <typename T>
  T get(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, data_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  void need(std::size_t n, const std::string& what) const {
    if (at_ > data_.size() || data_.size() - at_ < n)
      fail(ErrorCode::kFormat, source_ + ": the data ends at byte " + std::to_string(data_.size()) +
                                   " while reading " + what + " at byte " + std::to_string(at_) +
                                   ": the file is truncated");
  }

  std::string_view data_;
  std::string source_;
  std::size_t at_ = 0;
};

}  // namespace e2e::nn
