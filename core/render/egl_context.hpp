#pragma once
// A headless OpenGL 3.3 core context through EGL, with no window system.
//
// Which EGL display is used:
// 1. The EGL device platform (EGL_EXT_device_enumeration + EGL_EXT_platform_device): works on
//    NVIDIA's EGL driver and on Mesa (llvmpipe shows up as a software device). The environment
//    variable E2E_EGL_DEVICE=<index> picks a device (like MUJOCO_EGL_DEVICE_ID); without it the
//    devices are tried in order and the first that gives a context wins.
// 2. Mesa's surfaceless platform (EGL_MESA_platform_surfaceless), when no device works.
// E2E_EGL_PLATFORM=device|surfaceless restricts the choice to one of them.
// Failure to get any context is Error(kRender) whose message says what was tried and what to
// install. Rendering goes to framebuffer objects; the context has no default framebuffer.
//
// Threads: each EglContext is its own GL context. A context is current on at most one thread; use
// an object from one thread at a time (Current binds it for a scope and restores whatever was
// current before). Several contexts in several threads at once are fine.
#include <string>

namespace e2e::render {

struct EglOptions {
  // Device index; -1 reads E2E_EGL_DEVICE, and when that is unset tries every device.
  int device = -1;
  // Which platforms may be tried (before E2E_EGL_PLATFORM narrows them further). Tests turn both
  // off to see the error a machine without EGL gives.
  bool allow_device_platform = true;
  bool allow_surfaceless_platform = true;
};

class EglContext {
 public:
  explicit EglContext(const EglOptions& options = {});
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  // What was chosen, e.g. "EGL device 0 (EGL_MESA_device_software): llvmpipe (LLVM 15.0.6, 256
  // bits), OpenGL 4.5 (Core Profile) Mesa 22.3.6".
  const std::string& description() const { return description_; }
  // A CPU rasteriser (Mesa's llvmpipe or softpipe): readbacks synchronise with its threads.
  bool software() const { return software_; }

  // Binds the context to the calling thread for its lifetime, then restores the previous binding.
  class Current {
   public:
    explicit Current(const EglContext& context);
    ~Current();
    Current(const Current&) = delete;
    Current& operator=(const Current&) = delete;

   private:
    void* display_;
    void* previous_display_;
    void* previous_draw_;
    void* previous_read_;
    void* previous_context_;
    unsigned previous_api_;
    bool switched_;
  };

 private:
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  std::string description_;
  bool software_ = false;
};

}  // namespace e2e::render
