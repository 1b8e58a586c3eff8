#include "core/render/egl_context.hpp"

#include <EGL/egl.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "core/base/error.hpp"

namespace e2e::render {
namespace {

// Sets an environment variable for one scope (tests in one program run one at a time).
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old, had_ = true;
    setenv(name, value, 1);
  }
  ~ScopedEnv() {
    if (had_) {
      setenv(name_, old_.c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }

 private:
  const char* name_;
  std::string old_;
  bool had_ = false;
};

std::string render_error(const EglOptions& options) {
  try {
    EglContext context(options);
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kRender);
    return e.what();
  }
  return "";
}

TEST(EglContext, CreatesAHeadlessCoreContext) {
  EglContext context;
  EXPECT_NE(context.description().find("OpenGL"), std::string::npos) << context.description();
  EglContext::Current current(context);
}

TEST(EglContext, CurrentRestoresWhatWasCurrentBefore) {
  EglContext a, b;
  ASSERT_EQ(eglGetCurrentContext(), EGL_NO_CONTEXT);
  {
    EglContext::Current outer(a);
    const EGLContext ours = eglGetCurrentContext();
    EXPECT_NE(ours, EGL_NO_CONTEXT);
    {
      EglContext::Current inner(b);
      EXPECT_NE(eglGetCurrentContext(), ours);
    }
    EXPECT_EQ(eglGetCurrentContext(), ours);
  }
  EXPECT_EQ(eglGetCurrentContext(), EGL_NO_CONTEXT);
  // Released, the context can be made current on another thread.
  std::thread([&a] { EglContext::Current elsewhere(a); }).join();
}

TEST(EglContext, NoEglPlatformGivesTheDocumentedError) {
  EglOptions none;
  none.allow_device_platform = false;
  none.allow_surfaceless_platform = false;
  const std::string msg = render_error(none);
  EXPECT_NE(msg.find("no EGL device and no surfaceless platform"), std::string::npos) << msg;
  EXPECT_NE(msg.find("install"), std::string::npos) << msg;
  EXPECT_NE(msg.find("libegl-mesa0"), std::string::npos) << msg;
}

TEST(EglContext, MissingDeviceIndexIsAnError) {
  ScopedEnv env("E2E_EGL_DEVICE", "97");
  const std::string msg = render_error({});
  EXPECT_NE(msg.find("EGL device 97 was asked for (E2E_EGL_DEVICE)"), std::string::npos) << msg;
  EglOptions explicit_device;
  explicit_device.device = 98;
  EXPECT_NE(render_error(explicit_device).find("EGL device 98"), std::string::npos);
}

TEST(EglContext, MalformedEnvironmentIsAnError) {
  {
    ScopedEnv env("E2E_EGL_DEVICE", "first");
    EXPECT_NE(render_error({}).find("E2E_EGL_DEVICE='first' is not a device index"),
              std::string::npos);
  }
  ScopedEnv env("E2E_EGL_PLATFORM", "x11");
  EXPECT_NE(render_error({}).find("E2E_EGL_PLATFORM='x11' is not one of"), std::string::npos);
}

TEST(EglContext, EachPlatformWorksAlone) {
  for (const char* platform : {"device", "surfaceless"}) {
    ScopedEnv env("E2E_EGL_PLATFORM", platform);
    EglContext context;
    EXPECT_NE(context.description().find(platform == std::string("device") ? "EGL device"
                                                                           : "surfaceless"),
              std::string::npos)
        << context.description();
  }
}

TEST(EglContext, ContextsInSeveralThreadsAtOnce) {
  std::vector<std::thread> threads;
  std::vector<int> ok(4, 0);
  for (std::size_t i = 0; i < ok.size(); ++i) {
    threads.emplace_back([&ok, i] {
      EglContext context;
      for (int k = 0; k < 20; ++k) EglContext::Current current(context);
      ok[i] = 1;
    });
  }
  for (std::thread& t : threads) t.join();
  for (int v : ok) EXPECT_EQ(v, 1);
}

}  // namespace
}  // namespace e2e::render
