#pragma once
// One collection worker's tools: its own env (a World, its expert and, once the town is known, its
// cameras with their own EGL context), and the loop that drives the expert through a planned
// episode and records every frame_stride-th step. The camera frame of a step is rendered while the
// world computes that step, and PNG encoding runs on the shared writer's threads.
//
// With a learner (CampaignConfig::learner, DAgger) the model drives instead, from the centre
// camera rendered at every step (it needs the frame before it acts, so frames are not overlapped
// with the step then), and the expert's command replaces the model's with probability
// expert_share; the expert labels every frame either way.
#include <atomic>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/agents/model_driver.hpp"
#include "core/data/campaign_config.hpp"
#include "core/data/png_write_queue.hpp"
#include "core/env/env.hpp"

namespace e2e::data {

struct EpisodeOutcome {
  bool complete = false;
  std::int64_t frames = 0;  // recorded (and counted)
};

class EpisodeCollector {
 public:
  EpisodeCollector(const CampaignConfig& config, PngWriteQueue& writer);
  ~EpisodeCollector();

  // Records the episode into config.out/<plan.name>; `counter` grows by one per recorded frame
  // (for progress). Incomplete when `stop` was raised before the end: nothing of the episode is
  // left on disk then.
  EpisodeOutcome record(const EpisodePlan& plan, const std::atomic<bool>& stop,
                        std::atomic<std::int64_t>& counter);

 private:
  const CampaignConfig& config_;
  PngWriteQueue& writer_;
  env::Env env_;
  std::unique_ptr<agents::ModelDriver> learner_;
  std::vector<std::uint8_t> frame_;             // the cameras' images one after another
  std::vector<std::span<std::uint8_t>> spans_;  // each camera's image in frame_
};

}  // namespace e2e::data
