#pragma once
// What a recording holds (./e2e data stats): observations and episodes, counts per HLC, per
// traffic-light state, per weather and per traffic setting, a steering histogram, and the shares of
// stationary, noisy and recovering frames.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/data/recording.hpp"

namespace e2e::data {

// Frames slower than this count as stationary (waiting at a light, behind a car).
inline constexpr double kStationaryKmh = 0.5;

struct RecordingStats {
  int episodes = 0;
  std::int64_t observations = 0;
  std::array<std::int64_t, 4> per_hlc{};    // by LogRow::hlc
  std::array<std::int64_t, 4> per_light{};  // by LogRow::traffic_light
  std::map<std::string, std::int64_t> per_weather;
  std::map<int, std::int64_t> per_vehicles;
  std::vector<double> steer_edges;  // histogram bin edges over [-1, 1]
  std::vector<std::int64_t> steer_counts;
  double stationary_share = 0, noise_share = 0, recovery_share = 0;  // of frames
  double noise_episode_share = 0, recovery_episode_share = 0;
  double duration_s = 0;  // simulated time recorded
  BadDataReport bad;
};

RecordingStats recording_stats(const std::vector<EpisodeRecord>& episodes, int steer_bins = 20);
// {"observations", "episodes", "per_hlc": {"follow_lane", ...}, "per_traffic_light": {"none",
//  ...}, "per_weather", "per_vehicles", "steering_histogram": {"edges", "counts"},
//  "stationary_share", "noise_share", "recovery_share", "noise_episode_share",
//  "recovery_episode_share", "duration_s", "skipped": {...}}
std::string stats_json(const RecordingStats& stats);

}  // namespace e2e::data
