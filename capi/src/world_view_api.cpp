// e2e_world_vehicles / _lights / _draw_topdown: what a top-down view of a world needs.
#include <algorithm>
#include <memory>
#include <string>

#include <opencv2/imgproc.hpp>

#include "capi/src/api_guard.hpp"
#include "capi/src/world_handle.hpp"
#include "e2e/e2e.h"

using e2e::ErrorCode;
using e2e::fail;
using e2e::capi::api_call;
using e2e::capi::world_with_episode;

namespace {

// The size-query convention for arrays (e2e_base.h): *n_out gets the count; buf NULL only asks; a
// short buffer gets nothing (require_capacity before any write).
bool wants_items(const void* buf, size_t* n_out, size_t n) {
  if (n_out) *n_out = n;
  if (buf == nullptr) {
    if (n_out == nullptr) fail(ErrorCode::kInvalidArg, "both buf and n_out are NULL");
    return false;
  }
  return true;
}

void require_capacity(size_t cap, size_t n, const char* what) {
  if (cap < n) {
    fail(ErrorCode::kBufferTooSmall,
         "buf holds " + std::to_string(cap) + " " + what + ", there are " + std::to_string(n));
  }
}

}  // namespace

extern "C" {

E2E_API e2e_status_t e2e_world_vehicles(const e2e_world_t* world, e2e_vehicle_pose_t* buf,
                                        size_t cap, size_t* n_out) {
  return api_call("e2e_world_vehicles", [&] {
    const e2e_world& cw = world_with_episode(world);
    // The snapshot is scratch of the handle, not part of its observable state.
    e2e_world& w = const_cast<e2e_world&>(cw);
    w.env.world().snapshot(w.snapshot);
    const auto& vs = w.snapshot.vehicles;
    if (!wants_items(buf, n_out, vs.size())) return;
    require_capacity(cap, vs.size(), "vehicles");
    for (size_t i = 0; i < vs.size(); ++i) {
      const e2e::world::VehicleSnapshot& v = vs[i];
      e2e_vehicle_pose_t p{};
      p.id = v.id;
      p.ego = v.ego;
      p.x = v.pose.position.x;
      p.y = v.pose.position.y;
      p.z = v.pose.position.z;
      p.yaw = v.pose.yaw;
      p.length = v.dimensions.length;
      p.width = v.dimensions.width;
      p.height = v.dimensions.height;
      p.speed_mps = v.speed_mps;
      p.braking = v.braking;
      p.r = v.color[0];
      p.g = v.color[1];
      p.b = v.color[2];
      buf[i] = p;
    }
  });
}

E2E_API e2e_status_t e2e_world_lights(const e2e_world_t* world, e2e_light_t* buf, size_t cap,
                                      size_t* n_out) {
  return api_call("e2e_world_lights", [&] {
    const e2e_world& w = world_with_episode(world);
    const auto& lights = w.env.world().network().traffic_lights();
    const auto& states = w.env.world().lights().states();
    if (!wants_items(buf, n_out, lights.size())) return;
    require_capacity(cap, lights.size(), "lights");
    for (size_t i = 0; i < lights.size(); ++i) {
      e2e_light_t l{};
      l.state = i < states.size() ? static_cast<int32_t>(states[i]) : E2E_LIGHT_NONE;
      l.x = lights[i].position.x;
      l.y = lights[i].position.y;
      buf[i] = l;
    }
  });
}

E2E_API e2e_status_t e2e_world_draw_topdown(e2e_world_t* world, double pixels_per_m, uint8_t* buf,
                                            size_t cap, size_t* needed, int32_t* width,
                                            int32_t* height) {
  return api_call("e2e_world_draw_topdown", [&] {
    e2e_world& w = world_with_episode(world);
    if (!w.view || !w.view->shows(w.env.world(), pixels_per_m)) {
      w.view.reset();
      w.view = std::make_unique<e2e::eval::TopdownView>(w.env.world(), pixels_per_m);
    }
    const cv::Size size = w.view->size();
    const size_t bytes = static_cast<size_t>(size.width) * static_cast<size_t>(size.height) * 3;
    if (needed) *needed = bytes;
    if (width) *width = size.width;
    if (height) *height = size.height;
    if (buf == nullptr) {
      if (needed == nullptr && width == nullptr && height == nullptr)
        fail(ErrorCode::kInvalidArg, "buf, needed, width and height are all NULL");
      return;
    }
    if (cap < bytes) {
      fail(ErrorCode::kBufferTooSmall, "buf holds " + std::to_string(cap) +
                                           " bytes, the picture needs " + std::to_string(bytes) +
                                           " (" + std::to_string(size.height) + " x " +
                                           std::to_string(size.width) + " x 3)");
    }
    w.view->draw(w.env.world(), w.frame);
    cv::Mat rgb(size, CV_8UC3, buf);
    cv::cvtColor(w.frame, rgb, cv::COLOR_BGR2RGB);
  });
}

}  // extern "C"
