#include "core/data/recording_stats.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "core/data/json_text.hpp"

namespace e2e::data {
namespace {

constexpr std::array<const char*, 4> kHlcNames{"follow_lane", "left", "right", "straight"};
constexpr std::array<const char*, 4> kLightNames{"none", "green", "yellow", "red"};

double share(std::int64_t part, std::int64_t whole) {
  return whole > 0 ? static_cast<double>(part) / static_cast<double>(whole) : 0.0;
}

template <typename Map>
std::string counts_object(const Map& m) {
  JsonObject o;
  for (const auto& [k, v] : m) {
    if constexpr (std::is_same_v<std::decay_t<decltype(k)>, int>)
      o.add(std::to_string(k), v);
    else
      o.add(k, v);
  }
  return o.str();
}

}  // namespace

RecordingStats recording_stats(const std::vector<EpisodeRecord>& episodes, int steer_bins) {
  RecordingStats s;
  s.episodes = static_cast<int>(episodes.size());
  steer_bins = std::max(1, steer_bins);
  for (int i = 0; i <= steer_bins; ++i) s.steer_edges.push_back(-1.0 + 2.0 * i / steer_bins);
  s.steer_counts.assign(static_cast<std::size_t>(steer_bins), 0);
  std::int64_t stationary = 0, noisy = 0, recovering = 0;
  int noise_episodes = 0, recovery_episodes = 0;
  for (const EpisodeRecord& ep : episodes) {
    noise_episodes += ep.meta.noise ? 1 : 0;
    recovery_episodes += ep.meta.recovery != "none" ? 1 : 0;
    s.duration_s += static_cast<double>(ep.rows.size()) * ep.meta.frame_stride * ep.meta.control_dt;
    for (const LogRow& r : ep.rows) {
      ++s.observations;
      ++s.per_hlc[static_cast<std::size_t>(r.hlc)];
      ++s.per_light[static_cast<std::size_t>(r.traffic_light)];
      ++s.per_weather[r.weather];
      ++s.per_vehicles[ep.meta.vehicles];
      const int bin = std::clamp(static_cast<int>(std::floor((r.steer + 1.0) / 2.0 * steer_bins)),
                                 0, steer_bins - 1);
      ++s.steer_counts[static_cast<std::size_t>(bin)];
      stationary += std::abs(r.speed_kmh) < kStationaryKmh ? 1 : 0;
      noisy += r.noise_active ? 1 : 0;
      recovering += r.recovery ? 1 : 0;
    }
  }
  s.stationary_share = share(stationary, s.observations);
  s.noise_share = share(noisy, s.observations);
  s.recovery_share = share(recovering, s.observations);
  s.noise_episode_share = share(noise_episodes, s.episodes);
  s.recovery_episode_share = share(recovery_episodes, s.episodes);
  return s;
}

std::string stats_json(const RecordingStats& s) {
  JsonObject hlc, light;
  for (std::size_t i = 0; i < 4; ++i) {
    hlc.add(kHlcNames[i], s.per_hlc[i]);
    light.add(kLightNames[i], s.per_light[i]);
  }
  std::string edges = "[", counts = "[";
  for (double e : s.steer_edges) edges += (edges.size() > 1 ? ", " : "") + json_number(e);
  for (std::int64_t c : s.steer_counts)
    counts += (counts.size() > 1 ? ", " : "") + std::to_string(c);
  std::string problems = "[";
  for (const std::string& p : s.bad.problems)
    problems += (problems.size() > 1 ? ", " : "") + json_quote(p);
  const std::string skipped = JsonObject()
                                  .add("episodes", s.bad.skipped_episodes)
                                  .add("rows", s.bad.skipped_rows)
                                  .add("frames", s.bad.skipped_frames)
                                  .add_raw("problems", problems + "]")
                                  .str();
  return JsonObject()
      .add("observations", s.observations)
      .add("episodes", s.episodes)
      .add_raw("per_hlc", hlc.str())
      .add_raw("per_traffic_light", light.str())
      .add_raw("per_weather", counts_object(s.per_weather))
      .add_raw("per_vehicles", counts_object(s.per_vehicles))
      .add_raw("steering_histogram",
               JsonObject().add_raw("edges", edges + "]").add_raw("counts", counts + "]").str())
      .add("stationary_share", s.stationary_share)
      .add("noise_share", s.noise_share)
      .add("recovery_share", s.recovery_share)
      .add("noise_episode_share", s.noise_episode_share)
      .add("recovery_episode_share", s.recovery_episode_share)
      .add("duration_s", s.duration_s)
      .add_raw("skipped", skipped)
      .str();
}

}  // namespace e2e::data
