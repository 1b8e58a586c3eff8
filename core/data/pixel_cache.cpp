#include "core/data/pixel_cache.hpp"

#include <fcntl.h>
#include <omp.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "core/base/checksum.hpp"
#include "core/base/error.hpp"
#include "core/base/file_read.hpp"
#include "core/base/first_exception.hpp"
#include "core/data/recording_layout.hpp"

namespace e2e::data {
namespace {

constexpr char kMagic[8] = {'E', '2', 'E', 'P', 'I', 'X', 'C', '1'};
constexpr std::uint32_t kVersion = 1;
constexpr std::size_t kHeaderBytes = 8 + 4 * 4 + 8;

std::uint64_t key_of(int episode, int camera, std::size_t row) {
  return static_cast<std::uint64_t>(episode) << 40 | static_cast<std::uint64_t>(camera) << 32 |
         static_cast<std::uint64_t>(row);
}

std::uint32_t set_crc(const TrainingSet& set) {
  return crc32(read_file(set.dir + "/set.json"));
}

std::vector<std::uint64_t> frame_keys(const TrainingSet& set) {
  std::vector<std::uint64_t> keys;
  for (const auto* items : {&set.samples, &set.sequences})
    for (const IndexItem& it : *items)
      for (const std::size_t row : it.rows) keys.push_back(key_of(it.episode, it.camera, row));
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return keys;
}

void put_u32(std::vector<unsigned char>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<unsigned char>(v >> (8 * i)));
}
void put_u64(std::vector<unsigned char>& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<unsigned char>(v >> (8 * i)));
}
std::uint32_t get_u32(const unsigned char* p) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = v << 8 | p[i];
  return v;
}
std::uint64_t get_u64(const unsigned char* p) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = v << 8 | p[i];
  return v;
}

// Writes all of `bytes` to fd or fails naming the file.
void write_all(int fd, const void* bytes, std::size_t n, const std::string& path) {
  const auto* p = static_cast<const char*>(bytes);
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w <= 0) fail(ErrorCode::kIo, path + ": cannot write (" + std::strerror(errno) + ")");
    p += w;
    n -= static_cast<std::size_t>(w);
  }
}

}  // namespace

std::string PixelCache::path(const std::string& set_dir) {
  return set_dir + "/pixels.cache";
}

PixelCache::~PixelCache() {
  if (map_ != nullptr) ::munmap(map_, map_bytes_);
}

std::unique_ptr<PixelCache> PixelCache::open(const TrainingSet& set) {
  const std::string file = path(set.dir);
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return nullptr;
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    ::close(fd);
    fail(ErrorCode::kIo, file + ": cannot stat");
  }
  const auto size = static_cast<std::size_t>(st.st_size);
  if (size < kHeaderBytes) {
    ::close(fd);
    fail(ErrorCode::kFormat, file + ": truncated pixel cache (" + std::to_string(size) + " bytes)");
  }
  void* map = ::mmap(nullptr, size, PROT_READ, MAP_SHARED, fd, 0);
  ::close(fd);
  if (map == MAP_FAILED) fail(ErrorCode::kIo, file + ": cannot map (" + std::strerror(errno) + ")");
  std::unique_ptr<PixelCache> c(new PixelCache());
  c->map_ = map;
  c->map_bytes_ = size;
  const auto* p = static_cast<const unsigned char*>(map);
  if (std::memcmp(p, kMagic, sizeof(kMagic)) != 0)
    fail(ErrorCode::kFormat, file + ": not a pixel cache (bad magic)");
  if (get_u32(p + 8) != kVersion)
    fail(ErrorCode::kFormat, file + ": pixel cache version " + std::to_string(get_u32(p + 8)) +
                                 ", this build reads " + std::to_string(kVersion));
  const std::uint32_t width = get_u32(p + 12), height = get_u32(p + 16), crc = get_u32(p + 20);
  c->count_ = get_u64(p + 24);
  c->frame_bytes_ = static_cast<std::size_t>(width) * height * 3;
  const std::size_t need = kHeaderBytes + 8 * c->count_ + c->count_ * c->frame_bytes_;
  if (c->count_ > size || need != size)
    fail(ErrorCode::kFormat, file + ": truncated or malformed pixel cache (" +
                                 std::to_string(size) + " bytes, its header says " +
                                 std::to_string(need) + ")");
  // Another set's, or this set's before it was prepared again: not used.
  if (static_cast<int>(width) != set.width || static_cast<int>(height) != set.height ||
      crc != set_crc(set))
    return nullptr;
  c->keys_ = reinterpret_cast<const std::uint64_t*>(p + kHeaderBytes);
  c->pixels_ = p + kHeaderBytes + 8 * c->count_;
  return c;
}

const std::uint8_t* PixelCache::frame(int episode, int camera, std::size_t row) const {
  const std::uint64_t k = key_of(episode, camera, row);
  const std::uint64_t* end = keys_ + count_;
  const std::uint64_t* at = std::lower_bound(keys_, end, k);
  if (at == end || *at != k) return nullptr;
  return pixels_ + static_cast<std::size_t>(at - keys_) * frame_bytes_;
}

void PixelCache::build(const TrainingSet& set, int threads, const ProgressFn& progress) {
  const std::vector<std::uint64_t> keys = frame_keys(set);
  const std::string file = path(set.dir);
  const std::string tmp = file + ".tmp-" + std::to_string(::getpid());
  const std::size_t frame_bytes = static_cast<std::size_t>(set.width) * set.height * 3;
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(ErrorCode::kIo, tmp + ": cannot create (" + std::strerror(errno) + ")");
  try {
    std::vector<unsigned char> head(kMagic, kMagic + sizeof(kMagic));
    put_u32(head, kVersion);
    put_u32(head, static_cast<std::uint32_t>(set.width));
    put_u32(head, static_cast<std::uint32_t>(set.height));
    put_u32(head, set_crc(set));
    put_u64(head, keys.size());
    for (const std::uint64_t k : keys) put_u64(head, k);
    write_all(fd, head.data(), head.size(), tmp);
    // Chunks decoded in parallel, written in order.
    constexpr std::size_t kChunk = 256;
    std::vector<std::uint8_t> chunk(kChunk * frame_bytes);
    std::vector<std::string> errors(kChunk);
    const int nt = threads > 0 ? threads : omp_get_max_threads();
    for (std::size_t at = 0; at < keys.size(); at += kChunk) {
      const std::size_t n = std::min(kChunk, keys.size() - at);
      FirstException thrown;
#pragma omp parallel for schedule(dynamic, 1) num_threads(nt)
      for (std::size_t i = 0; i < n; ++i)
        thrown.run([&] {
          const std::uint64_t k = keys[at + i];
          const auto& ep = set.episodes[static_cast<std::size_t>(k >> 40)];
          const auto camera = static_cast<std::size_t>((k >> 32) & 0xFF);
          const LogRow& row = ep.rows[static_cast<std::size_t>(k & 0xFFFFFFFFull)];
          const std::string img =
              ep.dir + "/" + image_file(row.frame, ep.meta.cameras[camera].name);
          errors[i].clear();
          try {
            const cv::Mat bgr = cv::imread(img, cv::IMREAD_COLOR);
            if (bgr.empty())
              errors[i] = img + (std::filesystem::exists(img) ? ": cannot decode the PNG"
                                                              : ": missing image");
            else if (bgr.cols != set.width || bgr.rows != set.height || !bgr.isContinuous())
              errors[i] = img + ": image is " + std::to_string(bgr.cols) + "x" +
                          std::to_string(bgr.rows) + ", expected " + std::to_string(set.width) +
                          "x" + std::to_string(set.height);
            else
              std::memcpy(chunk.data() + i * frame_bytes, bgr.data, frame_bytes);
          } catch (const std::exception& e) {
            errors[i] = img + ": " + e.what();
          }
        });
      thrown.rethrow();
      for (std::size_t i = 0; i < n; ++i)
        if (!errors[i].empty()) fail(ErrorCode::kIo, "pixel cache: " + errors[i]);
      write_all(fd, chunk.data(), n * frame_bytes, tmp);
      if (progress) {
        Progress p;
        p.stage = "cache";
        p.done = at + n;
        p.total = keys.size();
        p.message = "decoding the set's images once";
        if (!progress(p)) fail(ErrorCode::kBadState, "cancelled");
      }
    }
    if (::fsync(fd) != 0) fail(ErrorCode::kIo, tmp + ": cannot sync");
    const int closing = fd;
    fd = -1;
    if (::close(closing) != 0) fail(ErrorCode::kIo, tmp + ": cannot close");
    std::filesystem::rename(tmp, file);
  } catch (...) {
    if (fd >= 0) ::close(fd);
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw;
  }
}

}  // namespace e2e::data
