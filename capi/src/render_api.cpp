// e2e_world_render_* / camera_layout / set_render_pose / render_device: a world's camera frames,
// chase pictures and renderer (e2e_render.h).
#include <span>
#include <string>

#include "capi/src/api_guard.hpp"
#include "capi/src/world_handle.hpp"
#include "core/render/renderer.hpp"
#include "e2e/e2e.h"

using e2e::ErrorCode;
using e2e::fail;
using e2e::capi::api_call;
using e2e::capi::require_arg;
using e2e::capi::world_with_episode;

static_assert(E2E_MAX_FRAMES_IN_FLIGHT == e2e::render::Renderer::kMaxFramesInFlight);

namespace {

// The size-query convention for a picture of `bytes` with `count` images of height x width:
// false when the caller only asked. Messages are built only on failure, so that a frame loop
// allocates nothing.
bool wants_bytes(const uint8_t* buf, size_t cap, size_t* needed, size_t bytes, int count,
                 int height, int width) {
  if (needed) *needed = bytes;
  if (buf == nullptr) {
    if (needed == nullptr) fail(ErrorCode::kInvalidArg, "both buf and needed are NULL");
    return false;
  }
  if (cap < bytes) {
    const std::string shape = (count > 1 ? std::to_string(count) + " x " : std::string()) +
                              std::to_string(height) + " x " + std::to_string(width) + " x 3";
    fail(ErrorCode::kBufferTooSmall, "buf holds " + std::to_string(cap) + " bytes, the picture (" +
                                         shape + ") needs " + std::to_string(bytes));
  }
  return true;
}

}  // namespace

extern "C" {

E2E_API e2e_status_t e2e_world_camera_layout(const e2e_world_t* world, int32_t* count,
                                             int32_t* height, int32_t* width, size_t* frame_bytes) {
  return api_call("e2e_world_camera_layout", [&] {
    const e2e_world& w = world_with_episode(world);
    if (count) *count = w.env.cameras().count();
    if (height) *height = w.env.cameras().enabled() ? w.env.cameras().height() : 0;
    if (width) *width = w.env.cameras().enabled() ? w.env.cameras().width() : 0;
    if (frame_bytes) *frame_bytes = w.env.cameras().frame_bytes();
  });
}

E2E_API e2e_status_t e2e_world_render_begin(e2e_world_t* world) {
  return api_call("e2e_world_render_begin", [&] {
    e2e_world& w = world_with_episode(world);
    w.env.cameras().begin(w.env.world());
  });
}

E2E_API e2e_status_t e2e_world_render_finish(e2e_world_t* world, uint8_t* buf, size_t cap,
                                             size_t* needed) {
  return api_call("e2e_world_render_finish", [&] {
    e2e_world& w = world_with_episode(world);
    const size_t bytes = w.env.cameras().frame_bytes();
    const e2e::env::Cameras& c = w.env.cameras();
    if (!wants_bytes(buf, cap, needed, bytes, c.count(), c.height(), c.width())) return;
    w.env.cameras().finish(std::span(buf, bytes));
  });
}

E2E_API e2e_status_t e2e_world_render_frames_in_flight(const e2e_world_t* world, int32_t* out) {
  return api_call("e2e_world_render_frames_in_flight", [&] {
    const e2e_world& w = world_with_episode(world);
    require_arg(out, "out");
    *out = w.env.cameras().frames_in_flight();
  });
}

E2E_API e2e_status_t e2e_world_render_chase(e2e_world_t* world, int32_t width, int32_t height,
                                            uint8_t* buf, size_t cap, size_t* needed) {
  return api_call("e2e_world_render_chase", [&] {
    e2e_world& w = world_with_episode(world);
    if (width < 1 || width > 4096 || height < 1 || height > 4096) {
      fail(ErrorCode::kInvalidArg, "width and height must be in 1..4096, got " +
                                       std::to_string(width) + " x " + std::to_string(height));
    }
    const size_t bytes = static_cast<size_t>(width) * static_cast<size_t>(height) * 3;
    if (!wants_bytes(buf, cap, needed, bytes, 1, height, width)) return;
    w.env.cameras().chase(w.env.world(), width, height, std::span(buf, bytes));
  });
}

E2E_API e2e_status_t e2e_world_set_render_pose(e2e_world_t* world, int32_t enabled, double x,
                                               double y, double yaw) {
  return api_call("e2e_world_set_render_pose", [&] {
    e2e_world& w = world_with_episode(world);
    if (enabled) {
      w.env.cameras().set_pose(x, y, yaw);
    } else {
      w.env.cameras().clear_pose();
    }
  });
}

E2E_API e2e_status_t e2e_world_render_device(const e2e_world_t* world, char* buf, size_t cap,
                                             size_t* needed) {
  return api_call("e2e_world_render_device", [&] {
    const e2e_world& w = world_with_episode(world);
    e2e::capi::copy_string_out(w.env.cameras().device(), buf, cap, needed);
  });
}

}  // extern "C"
