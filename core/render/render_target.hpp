#pragma once
// An offscreen framebuffer: RGBA8 colour and 24-bit depth renderbuffers, no multisampling.
#include "core/render/gl_objects.hpp"

namespace e2e::render {

class RenderTarget {
 public:
  RenderTarget() = default;
  // Error(kRender) when the driver reports the framebuffer incomplete.
  RenderTarget(int width, int height);

  void bind() const;
  GLuint framebuffer() const { return framebuffer_.get(); }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_ = 0, height_ = 0;
  GlRenderbuffer color_, depth_;
  GlFramebuffer framebuffer_;
};

}  // namespace e2e::render
