#include "core/render/readback_ring.hpp"

#include "core/base/error.hpp"

namespace e2e::render {

ReadbackRing::ReadbackRing(int slots, int width, int height) : width_(width), height_(height) {
  const GLsizeiptr bytes = static_cast<GLsizeiptr>(width) * height * 4;
  for (int i = 0; i < slots; ++i) {
    buffers_.push_back(make_buffer());
    glBindBuffer(GL_PIXEL_PACK_BUFFER, buffers_.back().get());
    glBufferData(GL_PIXEL_PACK_BUFFER, bytes, nullptr, GL_STREAM_READ);
  }
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
}

ReadbackRing::~ReadbackRing() {
  for (const Pending& p : queue_) glDeleteSync(p.fence);
}

void ReadbackRing::read() {
  if (pending() >= capacity()) {
    fail(ErrorCode::kBadState, "renderer: " + std::to_string(capacity()) +
                                   " frames are begun and not finished; finish_frame first");
  }
  const int slot = next_;
  next_ = (next_ + 1) % capacity();
  glBindBuffer(GL_PIXEL_PACK_BUFFER, buffers_[static_cast<std::size_t>(slot)].get());
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  queue_.push_back({slot, glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0)});
  // Start the work now rather than at the next synchronisation.
  glFlush();
}

const std::uint8_t* ReadbackRing::map_begin() {
  if (queue_.empty()) fail(ErrorCode::kBadState, "renderer: no frame begun; call begin_frame");
  const Pending p = queue_.front();
  glClientWaitSync(p.fence, GL_SYNC_FLUSH_COMMANDS_BIT, GL_TIMEOUT_IGNORED);
  glDeleteSync(p.fence);
  queue_.pop_front();
  glBindBuffer(GL_PIXEL_PACK_BUFFER, buffers_[static_cast<std::size_t>(p.slot)].get());
  const void* data = glMapBufferRange(
      GL_PIXEL_PACK_BUFFER, 0, static_cast<GLsizeiptr>(width_) * height_ * 4, GL_MAP_READ_BIT);
  if (data == nullptr) {
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    fail(ErrorCode::kRender, "renderer: mapping the readback buffer failed");
  }
  return static_cast<const std::uint8_t*>(data);
}

void ReadbackRing::map_end() {
  glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
}

}  // namespace e2e::render
