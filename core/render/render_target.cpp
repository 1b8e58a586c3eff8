#include "core/render/render_target.hpp"

#include <string>

#include "core/base/error.hpp"

namespace e2e::render {

RenderTarget::RenderTarget(int width, int height)
    : width_(width),
      height_(height),
      color_(make_renderbuffer()),
      depth_(make_renderbuffer()),
      framebuffer_(make_framebuffer()) {
  glBindRenderbuffer(GL_RENDERBUFFER, color_.get());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_.get());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.get());
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    fail(ErrorCode::kRender, "offscreen framebuffer " + std::to_string(width) + " x " +
                                 std::to_string(height) + " is incomplete (status " +
                                 std::to_string(status) + ")");
  }
}

void RenderTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
}

}  // namespace e2e::render
