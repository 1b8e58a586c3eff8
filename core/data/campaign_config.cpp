#include "core/data/campaign_config.hpp"

#include <array>
#include <cmath>
#include <cstdio>

#include "core/base/checksum.hpp"
#include "core/base/error.hpp"
#include "core/base/file_read.hpp"
#include "core/base/seeded_random.hpp"
#include "core/data/json_text.hpp"
#include "core/world/weather.hpp"

namespace e2e::data {
namespace {

// Fractional parts of i * alpha spread evenly over [0, 1) for every prefix (Weyl sequences); two
// different irrationals keep noise and recovery episodes from lining up.
bool in_share(int index, double alpha, double share) {
  const double x = static_cast<double>(index) * alpha + 0.5 * alpha;
  return x - std::floor(x) < share;
}
constexpr double kNoiseAlpha = 0.6180339887498949;      // golden ratio - 1
constexpr double kRecoveryAlpha = 0.41421356237309515;  // sqrt(2) - 1

std::uint64_t episode_seed(std::uint64_t campaign_seed, int index) {
  SeededRandom r(campaign_seed ^ (0xD1B54A32D192ED03ull * static_cast<std::uint64_t>(index + 1)));
  return r.next();
}

std::uint32_t file_crc32(const std::string& path) {
  return crc32(read_file(path));
}

}  // namespace

void validate_campaign(const CampaignConfig& c) {
  require(!c.town.empty(), "collect: town is empty");
  require(c.observations >= 1,
          "collect: observations must be at least 1, got " + std::to_string(c.observations));
  require(!c.weathers.empty(), "collect: give at least one weather");
  for (const std::string& w : c.weathers) world::weather_by_name(w);
  require(!c.vehicles.empty(), "collect: give at least one traffic setting (vehicles)");
  for (int v : c.vehicles)
    require(v >= 0 && v <= 300, "collect: vehicles must be 0..300, got " + std::to_string(v));
  require(c.noise_share >= 0 && c.noise_share <= 1, "collect: noise share must be in 0..1");
  require(c.recovery_share >= 0 && c.recovery_share <= 1,
          "collect: recovery share must be in 0..1");
  require(c.frame_stride >= 1, "collect: frame stride must be at least 1");
  require(c.episode_frames >= 1, "collect: episode frames must be at least 1");
  require(std::isfinite(c.route_length_m) && c.route_length_m >= 0,
          "collect: route length must be 0 (automatic) or positive");
  require(!c.out.empty(), "collect: out (the recording folder) is empty");
  require(c.jobs >= 0 && c.jobs <= 256, "collect: jobs must be 0..256");
  require(c.png_threads >= 0 && c.png_threads <= 256, "collect: png threads must be 0..256");
  require(c.png_compression >= 0 && c.png_compression <= 9, "collect: png compression is 0..9");
  require(std::isfinite(c.expert_share) && c.expert_share >= 0 && c.expert_share <= 1,
          "collect: expert share must be in 0..1");
  require(c.learner_sequence_interval >= 1, "collect: learner sequence interval must be >= 1");
  require(std::isfinite(c.learner_brake_threshold),
          "collect: learner brake threshold is not finite");
  if (c.learner.empty())
    require(c.expert_share == 0, "collect: an expert share needs a learner (a checkpoint)");
}

double campaign_route_length_m(const CampaignConfig& c) {
  if (c.route_length_m > 0) return c.route_length_m;
  // At the expert's typical 30 km/h with room for the waits at lights and a recovery: 1.5 times
  // the distance the episode's frames take, and never shorter than a few blocks.
  const double seconds = c.episode_frames * c.frame_stride * 0.05;
  return std::max(300.0, 1.5 * seconds * 30.0 / 3.6);
}

std::string episode_name(int index) {
  std::array<char, 16> buf{};
  std::snprintf(buf.data(), buf.size(), "ep%05d", index);
  return buf.data();
}

EpisodePlan plan_episode(const CampaignConfig& c, int index, std::int64_t frame_budget) {
  EpisodePlan p;
  p.index = index;
  p.name = episode_name(index);
  p.frame_budget = frame_budget;
  const std::size_t combos = c.weathers.size() * c.vehicles.size();
  const std::size_t combo = static_cast<std::size_t>(index) % combos;
  p.noise = in_share(index, kNoiseAlpha, c.noise_share);
  p.recovery = in_share(index, kRecoveryAlpha, c.recovery_share);
  world::EpisodeConfig& e = p.episode;
  e.seed = episode_seed(c.seed, index);
  e.town = c.town;
  e.route = world::RouteChoice::kRandom;
  e.random_route_length_m = campaign_route_length_m(c);
  e.weather = c.weathers[combo % c.weathers.size()];
  e.vehicles = c.vehicles[combo / c.weathers.size()];
  e.recovery = p.recovery ? world::RecoveryStart::kRandom : world::RecoveryStart::kNone;
  return p;
}

std::string campaign_identity_json(const CampaignConfig& c) {
  std::string weathers = "[", vehicles = "[";
  for (const std::string& w : c.weathers)
    weathers += (weathers.size() > 1 ? ", " : "") + json_quote(w);
  for (int v : c.vehicles) vehicles += (vehicles.size() > 1 ? ", " : "") + std::to_string(v);
  JsonObject identity;
  identity.add("town", c.town)
      .add("observations", c.observations)
      .add_raw("weathers", weathers + "]")
      .add_raw("vehicles", vehicles + "]")
      .add("noise_share", c.noise_share)
      .add("recovery_share", c.recovery_share)
      .add("seed", c.seed)
      .add("frame_stride", c.frame_stride)
      .add("episode_frames", c.episode_frames)
      .add("route_length_m", campaign_route_length_m(c));
  if (c.smooth_stops) identity.add("smooth_stops", true);  // absent in campaigns made before
  if (!c.learner.empty()) {
    // The checkpoint's content, not its path, is what the episodes depend on.
    identity.add("learner_crc32", static_cast<std::int64_t>(file_crc32(c.learner)))
        .add("expert_share", c.expert_share)
        .add("learner_sequence_interval", c.learner_sequence_interval)
        .add("learner_brake_threshold", c.learner_brake_threshold);
  }
  return identity.str() + "\n";
}

}  // namespace e2e::data
