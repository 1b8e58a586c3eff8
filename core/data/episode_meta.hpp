#pragma once
// meta.json of a recorded episode: how it was made (seeds, town, weather, traffic, disturbances,
// cameras, software) and how it ended. Its presence marks a complete episode: the recorder writes
// it into the temporary folder last, just before the rename.
#include <cstdint>
#include <string>
#include <vector>

#include "core/render/camera_rig.hpp"

namespace e2e::data {

struct EpisodeMeta {
  std::uint64_t seed = 0;
  std::uint64_t campaign_seed = 0;
  int index = 0;  // in the campaign
  std::string town, weather;
  int vehicles = 0;
  bool noise = false;
  std::string recovery = "none";  // the recovery start kind
  int frame_stride = 1;           // world steps between recorded frames
  double control_dt = 0.05;
  std::vector<render::CameraSpec> cameras;
  std::string software_version;
  std::int64_t frames = 0;  // recorded
  std::string end;          // how the episode ended: "completed", "stuck", ..., "frame_budget"
  // Collected with a learner driving (DAgger, CampaignConfig::learner): the share of its steps
  // the learner's command drove; -1 (and absent from meta.json) when the expert drove alone.
  double learner_share = -1;
};

std::string meta_json(const EpisodeMeta& meta);
// Reads DIR/meta.json. Error(kIo) naming the file when it is missing, kFormat with file and line
// when it is not a valid meta.json.
EpisodeMeta read_meta(const std::string& path);

}  // namespace e2e::data
