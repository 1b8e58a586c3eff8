#include "core/render/egl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdlib>
#include <cstring>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "core/base/error.hpp"
#include "core/render/gl_api.hpp"

namespace e2e::render {

namespace {

constexpr const char* kInstallHint =
    "install Mesa's EGL (Debian: libegl-mesa0 libgl1-mesa-dri) or an NVIDIA EGL driver";

bool has_extension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    const bool starts = p == list || p[-1] == ' ';
    const bool ends = p[n] == '\0' || p[n] == ' ';
    if (starts && ends) return true;
  }
  return false;
}

std::string egl_error_name(EGLint code) {
  switch (code) {
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    default:
      return "EGL error " + std::to_string(code);
  }
}

// Displays are initialised once per process and never terminated: eglTerminate ends a display for
// every user in the process (renderers in other threads included), and Mesa unloads its driver
// there, dropping allocations it never frees and paying the driver load again for the next
// renderer.
bool initialize_once(EGLDisplay display) {
  static std::mutex mutex;
  static std::set<EGLDisplay> initialized;
  std::lock_guard<std::mutex> lock(mutex);
  if (initialized.count(display) != 0) return true;
  EGLint major = 0, minor = 0;
  if (eglInitialize(display, &major, &minor) != EGL_TRUE) return false;
  initialized.insert(display);
  return true;
}

// Binds desktop OpenGL for a scope and rebinds what the thread had (EGL binds APIs per thread).
class OpenGlApiScope {
 public:
  OpenGlApiScope() : previous_(eglQueryAPI()) { ok_ = eglBindAPI(EGL_OPENGL_API) == EGL_TRUE; }
  ~OpenGlApiScope() { eglBindAPI(previous_); }
  OpenGlApiScope(const OpenGlApiScope&) = delete;
  OpenGlApiScope& operator=(const OpenGlApiScope&) = delete;
  bool ok() const { return ok_; }

 private:
  EGLenum previous_;
  bool ok_ = false;
};

struct Attempt {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  std::string failure;  // empty on success
};

// A 3.3 core context without a surface, initialising the display first.
Attempt create_context(EGLDisplay display, const std::string& what) {
  Attempt a;
  if (display == EGL_NO_DISPLAY) {
    a.failure = what + ": no display (" + egl_error_name(eglGetError()) + ")";
    return a;
  }
  if (!initialize_once(display)) {
    a.failure = what + ": eglInitialize failed (" + egl_error_name(eglGetError()) + ")";
    return a;
  }
  const char* ext = eglQueryString(display, EGL_EXTENSIONS);
  if (!has_extension(ext, "EGL_KHR_surfaceless_context")) {
    a.failure = what + ": no EGL_KHR_surfaceless_context";
    return a;
  }
  const OpenGlApiScope api;
  if (!api.ok()) {
    a.failure = what + ": no desktop OpenGL client API (eglBindAPI)";
    return a;
  }
  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!has_extension(ext, "EGL_KHR_no_config_context")) {
    const EGLint want[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                           EGL_NONE};
    EGLint n = 0;
    if (eglChooseConfig(display, want, &config, 1, &n) != EGL_TRUE || n < 1) {
      a.failure = what + ": no OpenGL-renderable EGL config";
      return a;
    }
  }
  const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                            3,
                            EGL_CONTEXT_MINOR_VERSION,
                            3,
                            EGL_CONTEXT_OPENGL_PROFILE_MASK,
                            EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                            EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, attribs);
  if (context == EGL_NO_CONTEXT) {
    a.failure = what + ": no OpenGL 3.3 core context (" + egl_error_name(eglGetError()) + ")";
    return a;
  }
  a.display = display;
  a.context = context;
  return a;
}

struct Devices {
  std::vector<EGLDeviceEXT> list;
  std::string missing;  // why the device platform is unavailable, empty when it is
};

Devices enumerate_devices() {
  Devices d;
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client, "EGL_EXT_device_enumeration") ||
      !has_extension(client, "EGL_EXT_platform_device")) {
    d.missing = "EGL device platform: no EGL_EXT_device_enumeration/EGL_EXT_platform_device";
    return d;
  }
  auto query = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  if (query == nullptr) {
    d.missing = "EGL device platform: eglQueryDevicesEXT missing";
    return d;
  }
  EGLint count = 0;
  if (query(0, nullptr, &count) != EGL_TRUE || count <= 0) {
    d.missing = "EGL device platform: no EGL device";
    return d;
  }
  d.list.resize(static_cast<std::size_t>(count));
  query(count, d.list.data(), &count);
  d.list.resize(static_cast<std::size_t>(count));
  if (d.list.empty()) d.missing = "EGL device platform: no EGL device";
  return d;
}

std::string device_name(EGLDeviceEXT device, int index) {
  auto query = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
      eglGetProcAddress("eglQueryDeviceStringEXT"));
  std::string name = "EGL device " + std::to_string(index);
  if (query != nullptr) {
    const char* ext = query(device, EGL_EXTENSIONS);
    if (ext != nullptr && *ext != '\0') name += " (" + std::string(ext) + ")";
  }
  return name;
}

Attempt try_device(EGLDeviceEXT device, const std::string& what) {
  return create_context(eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, device, nullptr), what);
}

Attempt try_surfaceless() {
  const std::string what = "Mesa surfaceless platform";
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client, "EGL_MESA_platform_surfaceless")) {
    Attempt a;
    a.failure = what + ": no EGL_MESA_platform_surfaceless";
    return a;
  }
  return create_context(
      eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr), what);
}

// The device index from E2E_EGL_DEVICE, -1 when unset.
int device_from_environment() {
  const char* env = std::getenv("E2E_EGL_DEVICE");
  if (env == nullptr || *env == '\0') return -1;
  char* end = nullptr;
  const long v = std::strtol(env, &end, 10);
  if (*end != '\0' || v < 0 || v > 1024) {
    fail(ErrorCode::kRender,
         "E2E_EGL_DEVICE='" + std::string(env) + "' is not a device index (0, 1, ...)");
  }
  return static_cast<int>(v);
}

void platforms_from_environment(bool& device, bool& surfaceless) {
  const char* env = std::getenv("E2E_EGL_PLATFORM");
  if (env == nullptr || *env == '\0') return;
  const std::string p(env);
  if (p == "device") {
    surfaceless = false;
  } else if (p == "surfaceless") {
    device = false;
  } else {
    fail(ErrorCode::kRender, "E2E_EGL_PLATFORM='" + p + "' is not one of: device, surfaceless");
  }
}

}  // namespace

EglContext::EglContext(const EglOptions& options) {
  bool allow_device = options.allow_device_platform;
  bool allow_surfaceless = options.allow_surfaceless_platform;
  platforms_from_environment(allow_device, allow_surfaceless);
  const int wanted = options.device >= 0 ? options.device : device_from_environment();

  std::vector<std::string> failures;
  Attempt chosen;
  std::string what;
  if (allow_device) {
    const Devices devices = enumerate_devices();
    if (wanted >= 0) {
      if (static_cast<std::size_t>(wanted) >= devices.list.size()) {
        fail(ErrorCode::kRender,
             "EGL device " + std::to_string(wanted) + " was asked for (E2E_EGL_DEVICE) but " +
                 (devices.missing.empty()
                      ? "EGL lists " + std::to_string(devices.list.size()) + " device(s)"
                      : devices.missing));
      }
      what = device_name(devices.list[static_cast<std::size_t>(wanted)], wanted);
      chosen = try_device(devices.list[static_cast<std::size_t>(wanted)], what);
      if (!chosen.failure.empty()) fail(ErrorCode::kRender, chosen.failure);
    } else {
      if (!devices.missing.empty()) failures.push_back(devices.missing);
      for (std::size_t i = 0; i < devices.list.size() && chosen.context == EGL_NO_CONTEXT; ++i) {
        what = device_name(devices.list[i], static_cast<int>(i));
        chosen = try_device(devices.list[i], what);
        if (!chosen.failure.empty()) failures.push_back(chosen.failure);
      }
    }
  } else {
    failures.push_back("EGL device platform: not allowed");
  }
  if (chosen.context == EGL_NO_CONTEXT) {
    if (allow_surfaceless) {
      what = "Mesa surfaceless platform";
      chosen = try_surfaceless();
      if (!chosen.failure.empty()) failures.push_back(chosen.failure);
    } else {
      failures.push_back("Mesa surfaceless platform: not allowed");
    }
  }
  if (chosen.context == EGL_NO_CONTEXT) {
    std::string msg = "no EGL device and no surfaceless platform gave an OpenGL 3.3 context (";
    for (std::size_t i = 0; i < failures.size(); ++i) msg += (i ? "; " : "") + failures[i];
    fail(ErrorCode::kRender, msg + "): " + kInstallHint);
  }
  display_ = chosen.display;
  context_ = chosen.context;

  Current current(*this);
  const auto str = [](GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  const std::string renderer = str(GL_RENDERER);
  description_ = what + ": " + renderer + ", OpenGL " + str(GL_VERSION);
  software_ = renderer.find("llvmpipe") != std::string::npos ||
              renderer.find("softpipe") != std::string::npos;
}

EglContext::~EglContext() {
  if (eglGetCurrentContext() == context_) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  eglDestroyContext(display_, context_);
}

EglContext::Current::Current(const EglContext& context)
    : display_(context.display_),
      previous_display_(eglGetCurrentDisplay()),
      previous_draw_(eglGetCurrentSurface(EGL_DRAW)),
      previous_read_(eglGetCurrentSurface(EGL_READ)),
      previous_context_(eglGetCurrentContext()),
      previous_api_(eglQueryAPI()),
      switched_(previous_api_ != EGL_OPENGL_API || previous_context_ != context.context_) {
  if (!switched_) return;
  eglBindAPI(EGL_OPENGL_API);
  if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context.context_) != EGL_TRUE) {
    eglBindAPI(previous_api_);
    fail(ErrorCode::kRender, "eglMakeCurrent failed (" + egl_error_name(eglGetError()) +
                                 "): is this renderer in use on another thread?");
  }
}

EglContext::Current::~Current() {
  if (!switched_) return;
  // EGL keeps one current context per client API and thread: give back the OpenGL slot to the
  // context that held it (or to none), then rebind the API the caller had bound.
  if (previous_api_ == EGL_OPENGL_API && previous_context_ != EGL_NO_CONTEXT) {
    eglMakeCurrent(previous_display_, previous_draw_, previous_read_, previous_context_);
  } else {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  eglBindAPI(previous_api_);
}

}  // namespace e2e::render
