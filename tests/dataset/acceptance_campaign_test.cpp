// The acceptance campaign: 2,000 observations in town1 over the paper's four weathers and
// two traffic settings, checked against the recorded files. About 30 s in a Release build; named
// Slow* so that the sanitizer run leaves it out.
#include <gtest/gtest.h>

#include <cmath>

#include "core/data/campaign.hpp"
#include "core/data/prepare.hpp"
#include "core/data/recording_stats.hpp"
#include "core/data/training_set.hpp"
#include "tests/dataset/synthetic_recording.hpp"

namespace e2e::data {
namespace {

TEST(SlowAcceptance, TwoThousandObservationsCoverWeathersTrafficCommandsAndLights) {
  CampaignConfig c;
  c.town = "town1";
  c.observations = 2000;
  c.vehicles = {0, 20};
  c.noise_share = 0.2;
  c.recovery_share = 0.2;
  c.seed = 5;
  c.jobs = 2;
  c.episode_frames = 125;
  c.frame_stride = 3;
  c.out = testing::fresh_dir("rec");
  c.software_version = "test";
  const CampaignResult r = run_campaign(c);
  EXPECT_EQ(r.observations, 2000);

  BadDataReport bad;
  RecordingOptions ro;
  ro.check_images = true;
  const RecordingStats s = recording_stats(load_recording(c.out, ro, bad));
  EXPECT_EQ(s.observations, 2000);
  EXPECT_EQ(bad.total(), 0);
  ASSERT_EQ(s.per_weather.size(), 4u);
  for (const auto& [weather, n] : s.per_weather) EXPECT_EQ(n, 500) << weather;
  ASSERT_EQ(s.per_vehicles.size(), 2u);
  for (const auto& [vehicles, n] : s.per_vehicles) EXPECT_EQ(n, 1000) << vehicles;
  for (int h = 0; h < 4; ++h) EXPECT_GT(s.per_hlc[static_cast<std::size_t>(h)], 0) << h;
  for (int l = 0; l < 4; ++l) EXPECT_GT(s.per_light[static_cast<std::size_t>(l)], 0) << l;
  EXPECT_GT(s.noise_share, 0);
  EXPECT_GT(s.recovery_share, 0);
  EXPECT_NEAR(s.noise_episode_share, 0.2, 1.0 / s.episodes);
  EXPECT_NEAR(s.recovery_episode_share, 0.2, 1.0 / s.episodes);

  PrepareOptions o;
  o.out = testing::fresh_dir("set");
  const PrepareResult p = prepare_training_set(c.out, o);
  // |steer| < 0.1 (our units) is about 85% of the frames; keeping 30% of them brings it to ~60%.
  EXPECT_LT(p.small_steer_share_after, 0.8 * p.small_steer_share_before);
  const auto set = load_training_set(o.out);
  std::array<std::int64_t, 4> per_hlc{};
  for (const IndexItem& it : set->samples) {
    const EpisodeRecord& ep = set->episodes[static_cast<std::size_t>(it.episode)];
    const LogRow& row = ep.rows[it.rows[0]];
    EXPECT_FALSE(row.noise_active);
    const std::string& cam = ep.meta.cameras[static_cast<std::size_t>(it.camera)].name;
    const double shift = cam == "left"    ? o.side_steer_shift
                         : cam == "right" ? -o.side_steer_shift
                                          : 0.0;
    EXPECT_NEAR(it.steer, std::clamp(row.steer + shift, -1.0, 1.0), 1e-6);
    ++per_hlc[static_cast<std::size_t>(row.hlc)];
  }
  EXPECT_EQ(per_hlc[1], per_hlc[2]);
  EXPECT_EQ(per_hlc[2], per_hlc[3]);
  for (const IndexItem& it : set->sequences) {
    const EpisodeRecord& ep = set->episodes[static_cast<std::size_t>(it.episode)];
    ASSERT_EQ(it.rows.size(), 5u);
    for (std::size_t k = 1; k < 5; ++k) {
      const std::int64_t step = ep.rows[it.rows[k]].frame - ep.rows[it.rows[k - 1]].frame;
      EXPECT_TRUE(step == 3 * c.frame_stride || (step <= 3 * c.frame_stride && it.rows[k - 1] == 0))
          << step;
    }
  }
}

}  // namespace
}  // namespace e2e::data
