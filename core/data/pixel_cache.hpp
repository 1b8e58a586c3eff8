#pragma once
// A prepared set's images decoded once (issue 12, item 4): SET/pixels.cache holds every frame any
// item of the set reads (each episode, camera and log row once) as the decoder gives it (BGR
// bytes, before augmentation), memory-mapped by every later reader, which then only augments
// and converts, as after a decode. Built atomically (a temporary file, then a rename) and checked
// against the set it was made from (set.json's CRC-32, the image size): a cache of another set or
// of an older version of this one is not used.
//
// File layout (little-endian): magic "E2EPIXC1", uint32 version (1), uint32 width, uint32 height,
// uint32 set.json CRC-32, uint64 frame count N; N uint64 keys, ascending (episode << 40 | camera
// << 32 | row); then N frames of height x width x 3 bytes in the keys' order.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "core/base/progress.hpp"
#include "core/data/training_set.hpp"

namespace e2e::data {

class PixelCache {
 public:
  ~PixelCache();
  PixelCache(const PixelCache&) = delete;
  PixelCache& operator=(const PixelCache&) = delete;

  // SET/pixels.cache when it exists and belongs to `set`; nullptr otherwise (no cache, or one of
  // another set). A file that claims to be a cache but is truncated or malformed is
  // Error(kFormat) naming it.
  static std::unique_ptr<PixelCache> open(const TrainingSet& set);
  // Decodes every frame the set's items read, on `threads` threads (0: all cores), into
  // SET/pixels.cache (replacing one of another set). A missing or undecodable image is the
  // reader's error naming the file; nothing is left behind then.
  static void build(const TrainingSet& set, int threads, const ProgressFn& progress = {});
  static std::string path(const std::string& set_dir);

  // The frame's BGR bytes, or nullptr when the cache does not hold it.
  const std::uint8_t* frame(int episode, int camera, std::size_t row) const;
  std::uint64_t frames() const { return count_; }

 private:
  PixelCache() = default;
  void* map_ = nullptr;
  std::size_t map_bytes_ = 0;
  const std::uint64_t* keys_ = nullptr;
  const std::uint8_t* pixels_ = nullptr;
  std::uint64_t count_ = 0;
  std::size_t frame_bytes_ = 0;
};

}  // namespace e2e::data
