// e2e_eval_*: the route benchmark over the C ABI.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>
#include <sstream>
#include <string>

#include "capi/src/api_guard.hpp"
#include "capi/src/handle_registry.hpp"
#include "capi/src/infraction_events.hpp"
#include "core/eval/benchmark_json.hpp"
#include "core/eval/route_benchmark.hpp"
#include "core/eval/topdown_video.hpp"
#include "core/eval/trajectory_plot.hpp"
#include "e2e/e2e.h"

using e2e::ErrorCode;
using e2e::fail;
using e2e::capi::api_call;
using e2e::capi::require_arg;
using e2e::capi::require_handle;
using e2e::capi::require_params;
using e2e::capi::write_sized;

struct e2e_eval {
  e2e::eval::BenchmarkResult result;
  int video_frames = 0;
};

namespace {

e2e_eval_params_t default_eval_params() {
  const e2e::eval::BenchmarkConfig c;
  const e2e::eval::TopdownVideoOptions v;
  e2e_eval_params_t p{};
  p.struct_size = sizeof(e2e_eval_params_t);
  p.agent = "autopilot";
  p.town = "town2";
  p.route = E2E_ROUTE_DEFAULT;
  p.random_route_length_m = c.random_route_length_m;
  p.runs = c.runs;
  p.vehicles = c.vehicles;
  p.seed = c.seed;
  p.weathers = nullptr;
  p.time_limit_s = c.time_limit_s;
  p.stuck_after_s = c.stuck_after_s;
  p.end_on_collision = c.end_on_collision;
  p.video_path = nullptr;
  p.video_pixels_per_m = v.pixels_per_m;
  p.video_frame_every = v.frame_every;
  const e2e::agents::ModelDriverOptions d;
  p.brake_threshold = d.brake_threshold;
  p.sequence_interval = d.sequence_interval;
  p.model_threads = d.threads;
  return p;
}

std::vector<std::string> split_weathers(const char* list) {
  if (list == nullptr || *list == '\0') return e2e::eval::kPaperWeathers;
  std::vector<std::string> out;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    item.erase(0, item.find_first_not_of(' '));
    item.erase(item.find_last_not_of(' ') + 1);
    if (item.empty())
      fail(ErrorCode::kInvalidArg,
           "params.weathers has an empty name: '" + std::string(list) + "'");
    out.push_back(item);
  }
  return out;
}

e2e::eval::BenchmarkConfig benchmark_config(const e2e_eval_params_t& p) {
  require_arg(p.town, "params.town");
  e2e::require(p.route == E2E_ROUTE_DEFAULT || p.route == E2E_ROUTE_RANDOM,
               "params.route must be E2E_ROUTE_DEFAULT (0) or E2E_ROUTE_RANDOM (1), got " +
                   std::to_string(p.route));
  e2e::eval::BenchmarkConfig c;
  c.town = p.town;
  c.route = p.route == E2E_ROUTE_RANDOM ? e2e::world::RouteChoice::kRandom
                                        : e2e::world::RouteChoice::kDefault;
  c.random_route_length_m = p.random_route_length_m;
  c.runs = p.runs;
  c.vehicles = p.vehicles;
  c.seed = p.seed;
  c.weathers = split_weathers(p.weathers);
  c.time_limit_s = p.time_limit_s;
  c.stuck_after_s = p.stuck_after_s;
  c.end_on_collision = p.end_on_collision != 0;
  return c;
}

}  // namespace

extern "C" {

E2E_DEFINE_DEFAULT_PARAMS(e2e_eval_default_params, e2e_eval_params_t, default_eval_params())

E2E_API e2e_status_t e2e_eval_run(const e2e_eval_params_t* params, e2e_eval_t** out) {
  return api_call("e2e_eval_run", [&] {
    e2e::capi::clear_last_result();
    const e2e_eval_params_t p = e2e::capi::read_params(params, default_eval_params(), "params");
    require_arg(out, "out");
    *out = nullptr;
    require_arg(p.agent, "params.agent");
    const e2e::eval::BenchmarkConfig config = benchmark_config(p);
    e2e::agents::ModelDriverOptions driver;
    driver.brake_threshold = p.brake_threshold;
    driver.sequence_interval = p.sequence_interval;
    driver.threads = p.model_threads;
    e2e::require(p.model_threads >= 0, "params.model_threads must be 0 (automatic) or more, got " +
                                           std::to_string(p.model_threads));
    auto agent = e2e::eval::make_agent(p.agent, driver);
    std::unique_ptr<e2e::eval::TopdownVideo> video;
    if (p.video_path != nullptr) {
      e2e::eval::TopdownVideoOptions v;
      v.pixels_per_m = p.video_pixels_per_m;
      v.frame_every = p.video_frame_every;
      video = std::make_unique<e2e::eval::TopdownVideo>(p.video_path, v, agent.get());
    }
    auto eval = std::make_unique<e2e_eval>();
    eval->result = e2e::eval::run_route_benchmark(
        config, *agent, e2e::capi::progress_bridge(p.progress, p.progress_user), video.get());
    eval->video_frames = video ? video->frames() : 0;
    std::string json =
        e2e::eval::benchmark_result_json(eval->result, video ? eval->video_frames : -1);
    *out = e2e::capi::adopt_handle(std::move(eval));
    e2e::capi::keep_job_result(std::move(json));
  });
}

E2E_API e2e_status_t e2e_eval_destroy(e2e_eval_t* eval) {
  return api_call("e2e_eval_destroy", [&] { e2e::capi::destroy_handle(eval, "eval"); });
}

E2E_API e2e_status_t e2e_eval_get_summary(const e2e_eval_t* eval, e2e_eval_summary_t* out) {
  return api_call("e2e_eval_get_summary", [&] {
    require_handle(eval, "eval");
    require_params(out, "out");
    const e2e::eval::BenchmarkSummary& s = eval->result.summary;
    e2e_eval_summary_t v{};
    v.struct_size = out->struct_size;
    v.runs = s.runs;
    v.completions = s.completions;
    v.route_completion_mean = s.route_completion.mean;
    v.route_completion_std = s.route_completion.std;
    v.minor_mean = s.minor.mean;
    v.minor_std = s.minor.std;
    v.moderate_mean = s.moderate.mean;
    v.moderate_std = s.moderate.std;
    v.severe_mean = s.severe.mean;
    v.severe_std = s.severe.std;
    v.catastrophic_mean = s.catastrophic.mean;
    v.catastrophic_std = s.catastrophic.std;
    v.driving_score_mean = s.driving_score_mean;
    std::copy(s.infractions_per_run.begin(), s.infractions_per_run.end(), v.infractions_per_run);
    v.video_frames = eval->video_frames;
    write_sized(v, out);
  });
}

E2E_API e2e_status_t e2e_eval_get_run(const e2e_eval_t* eval, int32_t index,
                                      e2e_eval_run_result_t* out) {
  return api_call("e2e_eval_get_run", [&] {
    require_handle(eval, "eval");
    require_params(out, "out");
    const auto& runs = eval->result.runs;
    if (index < 0 || static_cast<std::size_t>(index) >= runs.size()) {
      fail(ErrorCode::kInvalidArg,
           "index " + std::to_string(index) + " outside [0, " + std::to_string(runs.size()) + ")");
    }
    const e2e::eval::RunResult& r = runs[static_cast<std::size_t>(index)];
    e2e_eval_run_result_t v{};
    v.struct_size = out->struct_size;
    v.index = r.index;
    v.seed = r.seed;
    std::snprintf(v.weather, sizeof v.weather, "%s", r.weather.c_str());
    v.status = static_cast<int32_t>(r.status);
    v.completed = r.completed;
    v.route_completion = r.route_completion;
    v.route_length_m = r.route_length_m;
    v.penalty = r.penalty;
    v.driving_score = r.driving_score;
    v.duration_s = r.duration_s;
    v.steps = r.steps;
    v.minor = r.failures.minor;
    v.moderate = r.failures.moderate;
    v.severe = r.failures.severe;
    v.catastrophic = r.failures.catastrophic;
    std::copy(r.infractions.begin(), r.infractions.end(), v.infractions);
    write_sized(v, out);
  });
}

E2E_API e2e_status_t e2e_eval_get_trajectory(const e2e_eval_t* eval, int32_t index, float* xy,
                                             size_t cap_floats, size_t* needed_floats) {
  return api_call("e2e_eval_get_trajectory", [&] {
    require_handle(eval, "eval");
    require_arg(needed_floats, "needed_floats");
    const auto& runs = eval->result.runs;
    if (index < 0 || static_cast<std::size_t>(index) >= runs.size()) {
      fail(ErrorCode::kInvalidArg,
           "index " + std::to_string(index) + " outside [0, " + std::to_string(runs.size()) + ")");
    }
    const std::vector<float>& t = runs[static_cast<std::size_t>(index)].trajectory;
    *needed_floats = t.size();
    if (xy == nullptr) return;
    if (cap_floats < t.size())
      fail(ErrorCode::kBufferTooSmall, "xy holds " + std::to_string(cap_floats) +
                                           " floats, the trajectory has " +
                                           std::to_string(t.size()));
    std::copy(t.begin(), t.end(), xy);
  });
}

E2E_API e2e_status_t e2e_eval_get_events(const e2e_eval_t* eval, int32_t index, size_t first,
                                         e2e_infraction_event_t* buf, size_t cap, size_t* n_out) {
  return api_call("e2e_eval_get_events", [&] {
    require_handle(eval, "eval");
    const auto& runs = eval->result.runs;
    if (index < 0 || static_cast<std::size_t>(index) >= runs.size()) {
      fail(ErrorCode::kInvalidArg,
           "index " + std::to_string(index) + " outside [0, " + std::to_string(runs.size()) + ")");
    }
    e2e::capi::copy_events_out(runs[static_cast<std::size_t>(index)].events, first, buf, cap,
                               n_out);
  });
}

E2E_API e2e_status_t e2e_eval_draw_trajectories(const e2e_eval_t* eval, const char* path,
                                                double pixels_per_m) {
  return api_call("e2e_eval_draw_trajectories", [&] {
    require_handle(eval, "eval");
    require_arg(path, "path");
    e2e::eval::write_trajectories_png(eval->result, pixels_per_m == 0 ? 3.0 : pixels_per_m, path);
  });
}

}  // extern "C"
