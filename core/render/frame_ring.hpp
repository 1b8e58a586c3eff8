#pragma once
// Frames in flight. Each slot owns a render target and a pixel buffer object, so a frame can be
// drawn while the one before it is still being rasterised or read back.
//
// Where the readback goes depends on the driver. On a GPU, submit() queues glReadPixels into the
// slot's PBO behind the draws and fences it: the copy runs on the GPU while the caller simulates,
// and map_oldest() only waits for the fence. On a software rasteriser (llvmpipe) a readback into a
// PBO is a CPU copy that first waits for the rasteriser threads, so submit() only flushes the draws
// and map_oldest() reads back: the rasteriser works while the caller simulates either way.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

#include "core/render/gl_objects.hpp"
#include "core/render/render_target.hpp"

namespace e2e::render {

class FrameRing {
 public:
  FrameRing(int slots, int width, int height, bool defer_readback);
  ~FrameRing();
  FrameRing(const FrameRing&) = delete;
  FrameRing& operator=(const FrameRing&) = delete;

  int pending() const { return static_cast<int>(queue_.size()); }
  int capacity() const { return static_cast<int>(slots_.size()); }

  // The target the next frame draws into. Error(kBadState) when every slot holds a frame that
  // was not finished.
  const RenderTarget& next_target() const;
  // The frame drawn into next_target() is complete: start its readback (see above).
  void submit();

  // Waits for the oldest frame and calls `consume(rgba, row_bytes)` with its pixels mapped
  // (bottom row first, as OpenGL stores them); then frees its slot. Error(kBadState) when no frame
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
  struct Slot {
    RenderTarget target;
    GlBuffer pixels;
  };
  struct Pending {
    std::size_t slot;
    GLsync fence;  // null when the readback is deferred
  };
  void read_into_pixels(const Slot& slot) const;
  const std::uint8_t* map_begin();
  void map_end();

  int width_ = 0, height_ = 0;
  bool defer_readback_ = false;
  std::vector<Slot> slots_;
  std::deque<Pending> queue_;
  std::size_t next_ = 0;
};

}  // namespace e2e::render
