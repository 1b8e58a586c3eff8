// Small real campaigns in town2 (simulation, three cameras, PNG writes on two workers).
#include "core/data/campaign.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>

#include "core/base/error.hpp"
#include "core/base/file_read.hpp"
#include "core/data/recording.hpp"
#include "core/data/recording_layout.hpp"
#include "core/data/recording_stats.hpp"
#include "tests/dataset/synthetic_recording.hpp"

namespace e2e::data {
namespace {

namespace fs = std::filesystem;
using testing::fresh_dir;

CampaignConfig small_campaign(const std::string& out) {
  CampaignConfig c;
  c.town = "town2";
  c.observations = 60;
  c.episode_frames = 20;
  c.vehicles = {0, 5};
  c.weathers = {"ClearNoon", "CloudySunset"};
  c.noise_share = 0.5;
  c.recovery_share = 0.5;
  c.seed = 11;
  c.jobs = 2;
  c.shadow_map_size = 0;
  c.out = out;
  c.software_version = "test";
  return c;
}

TEST(Campaign, RecordsWholeEpisodesAndResumesWithoutLossOrDuplicates) {
  const CampaignConfig config = small_campaign(fresh_dir("rec"));
  std::uint64_t last_done = 0;
  bool saw_rate = false;
  const CampaignResult first = run_campaign(config, [&](const Progress& p) {
    EXPECT_EQ(p.stage, "collect");
    EXPECT_EQ(p.total, 60u);
    EXPECT_GE(p.done, last_done);
    last_done = p.done;
    saw_rate = saw_rate || p.message.find("obs/s") != std::string::npos;
    return true;
  });
  EXPECT_EQ(last_done, 60u);
  EXPECT_TRUE(saw_rate);
  EXPECT_EQ(first.observations, 60);
  EXPECT_EQ(first.recorded_observations, 60);
  EXPECT_GE(first.episodes, 3);

  BadDataReport bad;
  RecordingOptions ro;
  ro.check_images = true;
  const std::vector<EpisodeRecord> episodes = load_recording(config.out, ro, bad);
  ASSERT_EQ(static_cast<int>(episodes.size()), first.episodes);
  std::set<std::pair<std::string, int>> combos;
  std::int64_t rows = 0;
  for (const EpisodeRecord& ep : episodes) {
    EXPECT_EQ(ep.meta.frames, static_cast<std::int64_t>(ep.rows.size()));
    EXPECT_EQ(ep.meta.town, "town2");
    EXPECT_EQ(ep.meta.cameras.size(), 3u);
    EXPECT_EQ(ep.meta.software_version, "test");
    std::size_t images = 0;
    for (const auto& f : fs::directory_iterator(ep.dir + "/images")) images += f.is_regular_file();
    EXPECT_EQ(images, 3 * ep.rows.size());
    for (const LogRow& r : ep.rows) EXPECT_EQ(r.weather, ep.meta.weather);
    combos.insert({ep.meta.weather, ep.meta.vehicles});
    rows += static_cast<std::int64_t>(ep.rows.size());
  }
  EXPECT_EQ(rows, 60);
  EXPECT_EQ(combos.size(), 3u);  // three episodes over 2 weathers x 2 traffic settings

  // A rerun of the complete campaign records nothing.
  const CampaignResult again = run_campaign(config);
  EXPECT_EQ(again.recorded_observations, 0);
  EXPECT_EQ(again.kept_episodes, first.episodes);

  // As after a kill: one episode gone (it was in flight) and its temporary folder left behind.
  const std::string victim = config.out + "/" + episode_name(1);
  const std::string log_before = read_file(victim + "/log.csv");
  fs::rename(victim, config.out + "/" + std::string(kTempPrefix) + episode_name(1));
  const CampaignResult resumed = run_campaign(config);
  EXPECT_EQ(resumed.removed_temporaries, 1);
  EXPECT_EQ(resumed.recorded_episodes, 1);
  EXPECT_EQ(resumed.observations, 60);
  EXPECT_EQ(read_file(victim + "/log.csv"), log_before);  // the world is deterministic
  for (const auto& e : fs::directory_iterator(config.out))
    EXPECT_FALSE(e.path().filename().string().starts_with(kTempPrefix));

  CampaignConfig other = config;
  other.seed = 12;
  try {
    run_campaign(other);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArg);
    EXPECT_NE(std::string(e.what()).find("campaign.json"), std::string::npos);
  }
}

TEST(Campaign, CancelLeavesOnlyCompleteEpisodes) {
  CampaignConfig config = small_campaign(fresh_dir("cancel"));
  config.observations = 400;
  config.episode_frames = 100;
  try {
    run_campaign(config, [](const Progress& p) { return p.done < 30; });
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kBadState);
    EXPECT_STREQ(e.what(), "cancelled");
  }
  for (const auto& e : fs::directory_iterator(config.out)) {
    const std::string name = e.path().filename().string();
    EXPECT_FALSE(name.starts_with(kTempPrefix)) << name;
    if (e.is_directory()) {
      EXPECT_TRUE(fs::exists(e.path() / "meta.json")) << name;
    }
  }
}

TEST(Campaign, BadSettingsNameTheSetting) {
  CampaignConfig c = small_campaign(fresh_dir("bad"));
  c.weathers = {"Sunny"};
  EXPECT_THROW(run_campaign(c), Error);
  c = small_campaign(fresh_dir("bad2"));
  c.noise_share = 1.5;
  try {
    run_campaign(c);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("noise share"), std::string::npos);
  }
}

TEST(CampaignPlan, SpreadsCombinationsAndSharesEvenly) {
  CampaignConfig c;
  c.noise_share = 0.25;
  c.recovery_share = 0.5;
  std::map<std::pair<std::string, int>, int> combos;
  int noise = 0, recovery = 0;
  std::map<std::string, int> noise_by_weather;
  for (int i = 0; i < 80; ++i) {
    const EpisodePlan p = plan_episode(c, i, 10);
    EXPECT_EQ(p.name, episode_name(i));
    ++combos[{p.episode.weather, p.episode.vehicles}];
    noise += p.noise;
    recovery += p.recovery;
    noise_by_weather[p.episode.weather] += p.noise;
    EXPECT_EQ(plan_episode(c, i, 10).episode.seed, p.episode.seed);
  }
  EXPECT_EQ(combos.size(), 8u);
  for (const auto& [k, n] : combos) EXPECT_EQ(n, 10);
  EXPECT_NEAR(noise, 20, 1);
  EXPECT_NEAR(recovery, 40, 1);
  for (const auto& [w, n] : noise_by_weather) EXPECT_GT(n, 0) << w;
}

TEST(RecordingStats, CountsWhatTheLogsHold) {
  testing::SyntheticOptions o;
  o.episodes = 2;
  o.frames = 50;
  const std::string dir = testing::write_synthetic_recording(fresh_dir("rec"), o);
  BadDataReport bad;
  const RecordingStats s = recording_stats(load_recording(dir, {}, bad));
  EXPECT_EQ(s.observations, 100);
  EXPECT_EQ(s.episodes, 2);
  EXPECT_EQ(s.per_hlc[0] + s.per_hlc[1] + s.per_hlc[2] + s.per_hlc[3], 100);
  EXPECT_EQ(s.per_weather.at("ClearNoon"), 50);
  std::int64_t hist = 0;
  for (auto n : s.steer_counts) hist += n;
  EXPECT_EQ(hist, 100);
  EXPECT_GT(s.stationary_share, 0);
  EXPECT_LT(s.stationary_share, 0.3);
  const std::string json = stats_json(s);
  for (const char* key :
       {"\"observations\"", "\"per_hlc\"", "\"per_traffic_light\"", "\"per_weather\"",
        "\"steering_histogram\"", "\"stationary_share\"", "\"noise_share\"", "\"recovery_share\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
}

}  // namespace
}  // namespace e2e::data
