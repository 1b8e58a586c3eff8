#pragma once
// Asynchronous readback of a framebuffer through pixel buffer objects: read() queues a copy of
// the colour buffer into the next free PBO and fences it, so the rasteriser (llvmpipe's threads,
// or a GPU) finishes the frame while the caller simulates; map() waits for the oldest queued copy
// and hands out its pixels.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

#include "core/render/gl_objects.hpp"

namespace e2e::render {

class ReadbackRing {
 public:
  // `slots` PBOs of width x height RGBA8 pixels.
  ReadbackRing(int slots, int width, int height);
  ~ReadbackRing();
  ReadbackRing(const ReadbackRing&) = delete;
  ReadbackRing& operator=(const ReadbackRing&) = delete;

  int pending() const { return static_cast<int>(queue_.size()); }
  int capacity() const { return static_cast<int>(buffers_.size()); }

  // Copies the bound read framebuffer's colour into a free slot. Error(kBadState) when all slots
  // hold unread frames.
  void read();

  // Waits for the oldest frame and calls `consume(rgba, row_bytes)` with its pixels mapped
  // (bottom row first, as OpenGL stores them); then frees the slot. Error(kBadState) when none
  // is pending.
  template <typename Consume>
  void map_oldest(Consume consume) {
    const std::uint8_t* pixels = map_begin();
    try {
      consume(pixels, static_cast<std::size_t>(width_) * 4);
    } catch (...) {
      map_end();
      throw;
    }
    map_end();
  }

 private:
  const std::uint8_t* map_begin();
  void map_end();

  int width_ = 0, height_ = 0;
  std::vector<GlBuffer> buffers_;
  struct Pending {
    int slot;
    GLsync fence;
  };
  std::deque<Pending> queue_;
  int next_ = 0;
};

}  // namespace e2e::render
