// e2e_world_step_many: n worlds stepped on native threads (the library's work pool, its thread
// count from the call), with optional auto-reset, writing observations, rewards, episode ends and
// camera frames into caller arrays.

#include <algorithm>
#include <cstring>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "capi/src/api_guard.hpp"
#include "capi/src/handle_registry.hpp"
#include "capi/src/world_handle.hpp"
#include "core/base/work_pool.hpp"
#include "e2e/e2e.h"

using e2e::ErrorCode;
using e2e::fail;
using e2e::capi::api_call;
using e2e::capi::require_arg;

namespace {

e2e_step_many_params_t default_step_many_params() {
  e2e_step_many_params_t p{};
  p.struct_size = sizeof(e2e_step_many_params_t);
  p.threads = 0;
  p.auto_reset = 0;
  return p;
}

bool wants_images(const e2e_step_many_params_t& p) {
  return p.images != nullptr || p.final_images != nullptr;
}

std::span<uint8_t> frame_of(uint8_t* images, size_t i, const e2e_world& w,
                            const e2e_step_many_params_t& p) {
  return std::span(images + i * p.image_bytes, w.env.cameras().frame_bytes());
}

void require_cameras(const e2e_world& w, const e2e_step_many_params_t& p) {
  if (!w.env.cameras().enabled()) {
    fail(ErrorCode::kBadState,
         "params.images is set but the world renders no cameras (reset it with params.cameras)");
  }
  if (w.env.cameras().frame_bytes() > p.image_bytes) {
    fail(ErrorCode::kBufferTooSmall, "params.image_bytes is " + std::to_string(p.image_bytes) +
                                         ", the world's frame needs " +
                                         std::to_string(w.env.cameras().frame_bytes()));
  }
  if (w.env.cameras().frames_in_flight() > 0) {
    fail(ErrorCode::kBadState, "the world has frames in flight: finish them first");
  }
}

// Steps world i and, with params.images, begins the frame of its new state (finished by the
// second pass, so that the rasteriser works on it while the other worlds step).
void step_one(e2e_world* handle, size_t i, const e2e_control_t* controls,
              const e2e_step_many_params_t& p) {
  e2e_world& w = e2e::capi::world_with_episode(handle);
  if (wants_images(p)) require_cameras(w, p);
  if (controls) {
    w.env.step(e2e::capi::from_c_control(controls[i]));
  } else {
    w.env.step_expert();
  }
  const bool done = w.env.done();
  if (p.rewards) p.rewards[i] = w.env.reward();
  if (p.terminated) p.terminated[i] = w.env.terminated();
  if (p.truncated) p.truncated[i] = w.env.truncated();
  if (p.ended) p.ended[i] = done && p.auto_reset;
  if (done && p.auto_reset) {
    if (p.final_observations) {
      w.env.observe(std::span(p.final_observations + i * E2E_OBS_SIZE, E2E_OBS_SIZE));
    }
    if (p.final_images) w.env.cameras().render(w.env.world(), frame_of(p.final_images, i, w, p));
    e2e_world_params_t next = w.params;
    next.seed = e2e::env::next_episode_seed(next.seed);
    e2e::capi::reset_world(w, next);
  }
  if (p.observations) w.env.observe(std::span(p.observations + i * E2E_OBS_SIZE, E2E_OBS_SIZE));
  if (p.images) w.env.cameras().begin(w.env.world());
}

void finish_one(e2e_world* handle, size_t i, const e2e_step_many_params_t& p) {
  e2e_world& w = e2e::capi::world_with_episode(handle);
  if (w.env.cameras().frames_in_flight() > 0) w.env.cameras().finish(frame_of(p.images, i, w, p));
}

// The first failure by world index, so that the message does not depend on thread timing.
class FirstError {
 public:
  void record(size_t index, ErrorCode code, const std::string& message) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (index >= index_) return;
    index_ = index;
    code_ = code;
    message_ = message;
  }
  void rethrow() const {
    if (index_ == kNone) return;
    fail(code_, "worlds[" + std::to_string(index_) + "]: " + message_);
  }

 private:
  static constexpr size_t kNone = ~size_t{0};
  std::mutex mutex_;
  size_t index_ = kNone;
  ErrorCode code_ = ErrorCode::kInternal;
  std::string message_;
};

}  // namespace

extern "C" {

E2E_DEFINE_DEFAULT_PARAMS(e2e_step_many_default_params, e2e_step_many_params_t,
                          default_step_many_params())

E2E_API e2e_status_t e2e_world_step_many(e2e_world_t* const* worlds, const e2e_control_t* controls,
                                         size_t n, const e2e_step_many_params_t* params) {
  return api_call("e2e_world_step_many", [&] {
    const e2e_step_many_params_t p =
        e2e::capi::read_optional_params(params, default_step_many_params(), "params");
    if (n == 0) return;
    require_arg(worlds, "worlds");
    // A world twice would be stepped by two threads at once.
    {
      std::vector<std::pair<const e2e_world_t*, size_t>> seen(n);
      for (size_t i = 0; i < n; ++i) {
        // Every world before any is stepped: a dead one must not leave the others stepped.
        e2e::capi::require_handle(worlds[i], ("worlds[" + std::to_string(i) + "]").c_str());
        seen[i] = {worlds[i], i};
      }
      std::sort(seen.begin(), seen.end());
      for (size_t k = 1; k < n; ++k)
        if (seen[k].first == seen[k - 1].first)
          fail(ErrorCode::kInvalidArg,
               "worlds[" + std::to_string(std::min(seen[k - 1].second, seen[k].second)) +
                   "] and worlds[" + std::to_string(std::max(seen[k - 1].second, seen[k].second)) +
                   "] are the same world");
    }
    if (p.threads < 0) {
      fail(ErrorCode::kInvalidArg,
           "params.threads must be 0 (all cores) or positive, got " + std::to_string(p.threads));
    }
    const int cores = p.threads == 0
                          ? static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))
                          : p.threads;
    const int threads = static_cast<int>(std::min<size_t>(static_cast<size_t>(cores), n));
    FirstError error;
    const auto guarded = [&error](size_t i, auto&& body) {
      try {
        body();
      } catch (const e2e::Error& e) {
        error.record(i, e.code(), e.what());
      } catch (const std::exception& e) {
        error.record(i, ErrorCode::kInternal, std::string("internal error: ") + e.what());
      } catch (...) {
        error.record(i, ErrorCode::kInternal, "internal error (unknown exception)");
      }
    };
    // The library's own threads, which sleep between steps (core/base/work_pool.hpp).
    e2e::WorkPool& pool = e2e::WorkPool::shared();
    pool.run(threads, n,
             [&](size_t i) { guarded(i, [&] { step_one(worlds[i], i, controls, p); }); });
    if (p.images)
      pool.run(threads, n, [&](size_t i) { guarded(i, [&] { finish_one(worlds[i], i, p); }); });
    error.rethrow();
  });
}

}  // extern "C"
