#include <gtest/gtest.h>

#include "core/agents/expert_driver.hpp"
#include "core/agents/noise_injector.hpp"
#include "core/base/error.hpp"

namespace e2e::agents {
namespace {

TEST(NoiseInjector, BurstsWithinBoundsAndThrottleOnlyAboveTenKmh) {
  NoiseParams p;
  p.enabled = true;
  NoiseInjector n(p);
  n.reset(1);
  const world::VehicleControl clean{0.1, 0.5, 0, false, false};
  int noisy = 0, throttle_noisy_slow = 0;
  for (int i = 0; i < 4000; ++i) {
    const double speed = i < 2000 ? 5.0 : 30.0;
    const world::VehicleControl out = n.apply(clean, speed, 0.05);
    EXPECT_LE(std::abs(out.steer - clean.steer), p.max_steer + 1e-12);
    EXPECT_LE(std::abs(out.throttle - clean.throttle), p.max_throttle + 1e-12);
    if (n.noisy()) ++noisy;
    if (speed < 10 && out.throttle != clean.throttle) ++throttle_noisy_slow;
    if (!n.noisy()) {
      EXPECT_EQ(out.steer, clean.steer);
    }
  }
  EXPECT_GT(noisy, 200);   // bursts happen...
  EXPECT_LT(noisy, 2000);  // ...between quiet gaps
  EXPECT_EQ(throttle_noisy_slow, 0);
}

TEST(NoiseInjector, DisabledIsClean) {
  NoiseInjector n;
  const world::VehicleControl clean{0.3, 0.2, 0, false, false};
  for (int i = 0; i < 500; ++i) {
    const world::VehicleControl out = n.apply(clean, 30, 0.05);
    EXPECT_EQ(out.steer, clean.steer);
    EXPECT_FALSE(n.noisy());
  }
}

TEST(NoiseInjector, RejectsBadParameters) {
  NoiseParams p;
  p.max_steer = -0.1;
  EXPECT_THROW(NoiseInjector{p}, Error);
  p = {};
  p.min_gap_s = 5;
  p.max_gap_s = 1;
  EXPECT_THROW(NoiseInjector{p}, Error);
}

TEST(ExpertDriver, LabelIsTheExpertsCommandAndTheCarRecovers) {
  world::World w;
  world::EpisodeConfig c;
  c.town = "town1";
  c.vehicles = 0;
  w.reset(c);
  NoiseParams p;
  p.enabled = true;
  ExpertDriver d({}, p);
  d.reset(w, 7);
  int noisy = 0;
  for (int i = 0; i < 1200 && !w.done(); ++i) {
    const ExpertStep s = d.step(w);
    EXPECT_EQ(w.measurements().control.steer, s.applied.steer);
    if (s.noisy) {
      ++noisy;
      EXPECT_TRUE(s.applied.steer != s.expert.steer || s.applied.throttle != s.expert.throttle);
    } else {
      EXPECT_EQ(s.applied.steer, s.expert.steer);
    }
  }
  EXPECT_GT(noisy, 0);
  EXPECT_EQ(w.status(), world::EpisodeStatus::kRunning);
  EXPECT_EQ(w.counters().count(world::InfractionKind::kOffRoad), 0);
}

}  // namespace
}  // namespace e2e::agents
