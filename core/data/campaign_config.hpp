#pragma once
// The settings of a collection campaign (./e2e collect) and the episodes they plan. Episodes are
// named and seeded from the campaign seed and their index alone, so that a rerun of an interrupted
// campaign plans the same episodes and only records the ones that are missing.
#include <cstdint>
#include <string>
#include <vector>

#include "core/world/episode_config.hpp"

namespace e2e::data {

struct CampaignConfig {
  std::string town = "town1";
  std::int64_t observations = 1000;  // recorded frames in all
  std::vector<std::string> weathers{"ClearNoon", "CloudyNoon", "ClearSunset", "CloudySunset"};
  std::vector<int> vehicles{0, 20};  // traffic settings, spread evenly over the episodes
  double noise_share = 0.2;          // of the episodes, with the expert's noise bursts
  double recovery_share = 0.2;       // of the episodes, starting in a state to recover from
  std::uint64_t seed = 0;
  int frame_stride = 1;          // world steps (of 0.05 s) per recorded frame
  int episode_frames = 400;      // recorded frames per episode at most
  double route_length_m = 0;     // random route length; 0: long enough for episode_frames
  std::string out;               // the recording folder
  int jobs = 0;                  // parallel workers, each with a world and a renderer; 0: cores
  int png_threads = 0;           // PNG encoders; 0: as many as jobs
  int png_compression = 1;       // deflate level of the PNGs (png_encoder.hpp): 1 fastest .. 9
  int shadow_map_size = -1;      // -1: the renderer's default; 0: no shadows
  std::string software_version;  // written into every meta.json
  // The expert's smooth (IDM) stops of old instead of decisive ones (autopilot.hpp), for the
  // ablation of the models-that-drive issue.
  bool smooth_stops = false;
  // DAgger (the expert corrects the learner): with a learner checkpoint, the trained model drives
  // from the centre camera, and at each step the expert's command is applied instead with
  // probability expert_share (the mixing share beta). Every recorded frame is labelled with the
  // expert's clean command for the state the car is in, whoever drove it there. Empty: the expert
  // drives alone.
  std::string learner;
  double expert_share = 0.0;
  int learner_sequence_interval = 3;  // control steps between a sequence model's frames
  double learner_brake_threshold = 0.4;
};

struct EpisodePlan {
  int index = 0;
  std::string name;  // the folder name
  world::EpisodeConfig episode;
  bool noise = false;
  bool recovery = false;
  std::int64_t frame_budget = 0;
};

// Error(kInvalidArg) naming the setting that is out of range, an unknown weather or an empty list.
void validate_campaign(const CampaignConfig& config);
// The random route length used for the episodes.
double campaign_route_length_m(const CampaignConfig& config);
// Episode `index` with `frame_budget` frames to record: weather and traffic cycle through all
// combinations by index; noise and recovery follow low-discrepancy sequences so that each share
// holds within one episode in every prefix of the campaign, independently of the combination.
EpisodePlan plan_episode(const CampaignConfig& config, int index, std::int64_t frame_budget);
// "ep00042".
std::string episode_name(int index);
// The settings that define a campaign's episodes (not jobs or threads), as JSON: campaign.json.
std::string campaign_identity_json(const CampaignConfig& config);

}  // namespace e2e::data
