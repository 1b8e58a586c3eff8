#pragma once
// A collection campaign: the planned episodes recorded by parallel workers into one folder.
//
// Planning. The first round plans ceil(N / episode_frames) episodes whose frame budgets add up to
// the N observations asked for. Episodes that end early (route completed, stuck) record fewer
// frames; the next round plans new episodes for the shortfall, and so on until N frames exist.
// Every round depends only on the settings and on what earlier rounds recorded, which the world's
// determinism fixes, so a rerun plans the same episodes.
//
// Resuming. DIR/campaign.json holds the settings; a rerun with other settings is refused. Episodes
// whose folder (with meta.json) exists are kept and not recorded again; temporary folders of
// episodes that were in flight when the process died are deleted and those episodes recorded anew.
#include <cstdint>
#include <string>

#include "core/base/progress.hpp"
#include "core/data/campaign_config.hpp"

namespace e2e::data {

struct CampaignResult {
  int episodes = 0;               // complete in the folder
  std::int64_t observations = 0;  // recorded frames in the folder
  int recorded_episodes = 0;      // by this run
  std::int64_t recorded_observations = 0;
  int kept_episodes = 0;        // found complete and kept
  int removed_temporaries = 0;  // stale temporary folders deleted
  double elapsed_s = 0;
  double observations_per_s = 0;  // of this run's recording
};

// Progress: stage "collect", done/total in observations, a message with rate and ETA; reported
// from the calling thread. Cancelling stops the workers at their next frame; episodes in flight
// are removed and Error(kBadState, "cancelled") is thrown.
CampaignResult run_campaign(const CampaignConfig& config, const ProgressFn& progress = {});

// The result as JSON (the C ABI's last result, `./e2e collect --json`): episodes, observations,
// recorded_episodes, recorded_observations, kept_episodes, removed_temporaries, elapsed_s,
// obs_per_s.
std::string campaign_result_json(const CampaignResult& r);

}  // namespace e2e::data
