// e2e_collect_*, e2e_data_stats, e2e_prepare_*: recording and preparing driving data over the C
// ABI.
#include <algorithm>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "capi/src/api_guard.hpp"
#include "core/data/campaign.hpp"
#include "core/data/prepare.hpp"
#include "core/data/recording_stats.hpp"
#include "e2e/e2e.h"

using e2e::ErrorCode;
using e2e::fail;
using e2e::capi::api_call;
using e2e::capi::copy_job_result_out;
using e2e::capi::require_arg;
using e2e::capi::require_params;
using e2e::capi::write_sized;

namespace {

#define E2E_DATA_STR2(x) #x
#define E2E_DATA_STR(x) E2E_DATA_STR2(x)
constexpr const char* kVersion = "e2edrive " E2E_DATA_STR(E2E_VERSION_MAJOR) "." E2E_DATA_STR(
    E2E_VERSION_MINOR) "." E2E_DATA_STR(E2E_VERSION_PATCH);

std::vector<std::string> split_list(const char* list, const char* what) {
  std::vector<std::string> out;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    item.erase(0, item.find_first_not_of(' '));
    item.erase(item.find_last_not_of(' ') + 1);
    if (item.empty())
      fail(ErrorCode::kInvalidArg,
           std::string("params.") + what + " has an empty item: '" + list + "'");
    out.push_back(item);
  }
  return out;
}

e2e_collect_params_t default_collect_params() {
  const e2e::data::CampaignConfig c;
  e2e_collect_params_t p{};
  p.struct_size = sizeof(p);
  p.town = "town1";
  p.observations = c.observations;
  p.noise_share = c.noise_share;
  p.recovery_share = c.recovery_share;
  p.seed = c.seed;
  p.frame_stride = c.frame_stride;
  p.episode_frames = c.episode_frames;
  p.route_length_m = c.route_length_m;
  p.jobs = c.jobs;
  p.png_threads = c.png_threads;
  p.png_compression = c.png_compression;
  p.shadow_map_size = c.shadow_map_size;
  p.smooth_stops = c.smooth_stops;
  p.learner = nullptr;
  p.expert_share = c.expert_share;
  p.learner_sequence_interval = c.learner_sequence_interval;
  p.learner_brake_threshold = c.learner_brake_threshold;
  return p;
}

e2e::data::CampaignConfig campaign_config(const e2e_collect_params_t& p) {
  require_arg(p.town, "params.town");
  require_arg(p.out, "params.out");
  e2e::data::CampaignConfig c;
  c.town = p.town;
  c.observations = p.observations;
  if (p.weathers != nullptr && *p.weathers != '\0') c.weathers = split_list(p.weathers, "weathers");
  if (p.vehicles != nullptr && *p.vehicles != '\0') {
    c.vehicles.clear();
    for (const std::string& v : split_list(p.vehicles, "vehicles")) {
      std::size_t used = 0;
      int n = 0;
      try {
        n = std::stoi(v, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != v.size())
        fail(ErrorCode::kInvalidArg, "params.vehicles: '" + v + "' is not an integer");
      c.vehicles.push_back(n);
    }
  }
  c.noise_share = p.noise_share;
  c.recovery_share = p.recovery_share;
  c.seed = p.seed;
  c.frame_stride = p.frame_stride;
  c.episode_frames = p.episode_frames;
  c.route_length_m = p.route_length_m;
  c.out = p.out;
  c.jobs = p.jobs;
  c.png_threads = p.png_threads;
  c.png_compression = p.png_compression;
  c.shadow_map_size = p.shadow_map_size;
  c.smooth_stops = p.smooth_stops != 0;
  if (p.learner != nullptr) c.learner = p.learner;
  c.expert_share = p.expert_share;
  c.learner_sequence_interval = p.learner_sequence_interval;
  c.learner_brake_threshold = p.learner_brake_threshold;
  c.software_version = kVersion;
  return c;
}

e2e_data_read_params_t default_read_params() {
  e2e_data_read_params_t p{};
  p.struct_size = sizeof(p);
  p.steer_bins = 20;
  return p;
}

e2e_prepare_params_t default_prepare_params() {
  const e2e::data::PrepareOptions o;
  e2e_prepare_params_t p{};
  p.struct_size = sizeof(p);
  p.side_cameras = o.side_cameras;
  p.side_steer_shift = o.side_steer_shift;
  p.augment = o.augment;
  p.include_noisy = o.include_noisy;
  p.small_steer = o.small_steer;
  p.small_steer_keep = o.small_steer_keep;
  p.large_steer = o.large_steer;
  p.large_steer_copies = o.large_steer_copies;
  p.balance_hlc = o.balance_hlc;
  p.stationary_keep = o.stationary_keep;
  p.train_share = o.train_share;
  p.sequence_length = o.sequence_length;
  p.sequence_interval = o.sequence_interval;
  p.seed = o.seed;
  p.skip_bad = o.skip_bad;
  p.threads = o.threads;
  p.red_light_horizon_m = o.red_light_horizon_m;
  p.per_camera_balance = o.per_camera_balance;
  p.start_windows = o.start_windows;
  p.keyframe_copies = o.keyframe_copies;
  p.keyframe_change = o.keyframe_change;
  p.light_input = static_cast<std::int32_t>(o.light_input);
  p.brake_copies = o.brake_copies;
  return p;
}

}  // namespace

extern "C" {

E2E_DEFINE_DEFAULT_PARAMS(e2e_collect_default_params, e2e_collect_params_t,
                          default_collect_params())

E2E_API e2e_status_t e2e_collect_run(const e2e_collect_params_t* params,
                                     e2e_collect_result_t* out) {
  return api_call("e2e_collect_run", [&] {
    e2e::capi::clear_last_result();
    const e2e_collect_params_t p =
        e2e::capi::read_params(params, default_collect_params(), "params");
    require_params(out, "out");
    const e2e::data::CampaignResult r = e2e::data::run_campaign(
        campaign_config(p), e2e::capi::progress_bridge(p.progress, p.progress_user));
    e2e_collect_result_t v{};
    // The caller's size stays: an older caller that reuses the struct must not be told
    // (and later written) the library's larger one.
    v.struct_size = out->struct_size;
    v.episodes = r.episodes;
    v.observations = r.observations;
    v.recorded_episodes = r.recorded_episodes;
    v.recorded_observations = r.recorded_observations;
    v.kept_episodes = r.kept_episodes;
    v.removed_temporaries = r.removed_temporaries;
    v.elapsed_s = r.elapsed_s;
    v.observations_per_s = r.observations_per_s;
    write_sized(v, out);
    e2e::capi::keep_job_result(e2e::data::campaign_result_json(r));
  });
}

E2E_DEFINE_DEFAULT_PARAMS(e2e_data_read_default_params, e2e_data_read_params_t,
                          default_read_params())

E2E_API e2e_status_t e2e_data_stats(const char* recording_dir, const e2e_data_read_params_t* params,
                                    char* json, size_t cap, size_t* needed) {
  return api_call("e2e_data_stats", [&] {
    e2e::capi::clear_last_result();
    require_arg(recording_dir, "recording_dir");
    const e2e_data_read_params_t p =
        e2e::capi::read_optional_params(params, default_read_params(), "params");
    e2e::require(p.steer_bins >= 1 && p.steer_bins <= 1000, "params.steer_bins must be 1..1000");
    e2e::data::RecordingOptions o;
    o.skip_bad = p.skip_bad != 0;
    o.check_images = p.check_images != 0;
    o.threads = p.threads;
    e2e::data::BadDataReport bad;
    const auto episodes = e2e::data::load_recording(recording_dir, o, bad);
    e2e::data::RecordingStats stats = e2e::data::recording_stats(episodes, p.steer_bins);
    stats.bad = bad;
    copy_job_result_out(e2e::data::stats_json(stats), json, cap, needed);
  });
}

E2E_DEFINE_DEFAULT_PARAMS(e2e_prepare_default_params, e2e_prepare_params_t,
                          default_prepare_params())

E2E_API e2e_status_t e2e_prepare_run(const char* recording_dir, const e2e_prepare_params_t* params,
                                     char* json, size_t cap, size_t* needed) {
  return api_call("e2e_prepare_run", [&] {
    e2e::capi::clear_last_result();
    require_arg(recording_dir, "recording_dir");
    const e2e_prepare_params_t p =
        e2e::capi::read_params(params, default_prepare_params(), "params");
    require_arg(p.out, "params.out");
    e2e::data::PrepareOptions o;
    o.out = p.out;
    o.side_cameras = p.side_cameras != 0;
    o.side_steer_shift = p.side_steer_shift;
    o.augment = p.augment != 0;
    o.include_noisy = p.include_noisy != 0;
    o.small_steer = p.small_steer;
    o.small_steer_keep = p.small_steer_keep;
    o.large_steer = p.large_steer;
    o.large_steer_copies = p.large_steer_copies;
    o.balance_hlc = p.balance_hlc != 0;
    o.stationary_keep = p.stationary_keep;
    o.train_share = p.train_share;
    o.sequence_length = p.sequence_length;
    o.sequence_interval = p.sequence_interval;
    o.seed = p.seed;
    o.skip_bad = p.skip_bad != 0;
    o.threads = p.threads;
    o.red_light_horizon_m = p.red_light_horizon_m;
    o.per_camera_balance = p.per_camera_balance != 0;
    o.start_windows = p.start_windows != 0;
    o.keyframe_copies = p.keyframe_copies;
    o.keyframe_change = p.keyframe_change;
    o.brake_copies = p.brake_copies;
    if (p.light_input != 0 && p.light_input != 1)
      fail(ErrorCode::kInvalidArg, "prepare: light_input must be 0 (red) or 1 (not green), got " +
                                       std::to_string(p.light_input));
    o.light_input = static_cast<e2e::nn::LightInput>(p.light_input);
    const e2e::data::PrepareResult r = e2e::data::prepare_training_set(recording_dir, o);
    copy_job_result_out(e2e::data::prepare_result_json(r), json, cap, needed);
  });
}

}  // extern "C"
