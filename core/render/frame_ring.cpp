#include "core/render/frame_ring.hpp"

#include <string>

#include "core/base/error.hpp"

namespace e2e::render {

FrameRing::FrameRing(int slots, int width, int height, bool defer_readback)
    : width_(width), height_(height), defer_readback_(defer_readback) {
  const GLsizeiptr bytes = static_cast<GLsizeiptr>(width) * height * 4;
  for (int i = 0; i < slots; ++i) {
    slots_.push_back({RenderTarget(width, height), make_buffer()});
    glBindBuffer(GL_PIXEL_PACK_BUFFER, slots_.back().pixels.get());
    glBufferData(GL_PIXEL_PACK_BUFFER, bytes, nullptr, GL_STREAM_READ);
  }
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
}

FrameRing::~FrameRing() {
  for (const Pending& p : queue_) {
    if (p.fence != nullptr) glDeleteSync(p.fence);
  }
}

const RenderTarget& FrameRing::next_target() const {
  if (pending() >= capacity()) {
    fail(ErrorCode::kBadState, "renderer: " + std::to_string(capacity()) +
                                   " frames are begun and not finished; call finish_frame");
  }
  return slots_[next_].target;
}

void FrameRing::read_into_pixels(const Slot& slot) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, slot.target.framebuffer());
  glBindBuffer(GL_PIXEL_PACK_BUFFER, slot.pixels.get());
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
}

void FrameRing::submit() {
  Pending p{next_, nullptr};
  if (!defer_readback_) {
    read_into_pixels(slots_[next_]);
    p.fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
  }
  queue_.push_back(p);
  next_ = (next_ + 1) % slots_.size();
  // Start the work now rather than at the next synchronisation.
  glFlush();
}

const std::uint8_t* FrameRing::map_begin() {
  if (queue_.empty()) fail(ErrorCode::kBadState, "renderer: no frame begun; call begin_frame");
  const Pending p = queue_.front();
  queue_.pop_front();
  const Slot& slot = slots_[p.slot];
  if (p.fence != nullptr) {
    glClientWaitSync(p.fence, GL_SYNC_FLUSH_COMMANDS_BIT, GL_TIMEOUT_IGNORED);
    glDeleteSync(p.fence);
  } else {
    read_into_pixels(slot);
  }
  glBindBuffer(GL_PIXEL_PACK_BUFFER, slot.pixels.get());
  const void* data = glMapBufferRange(
      GL_PIXEL_PACK_BUFFER, 0, static_cast<GLsizeiptr>(width_) * height_ * 4, GL_MAP_READ_BIT);
  if (data == nullptr) {
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    fail(ErrorCode::kRender, "renderer: mapping the readback buffer failed");
  }
  return static_cast<const std::uint8_t*>(data);
}

void FrameRing::map_end() {
  glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
}

}  // namespace e2e::render
