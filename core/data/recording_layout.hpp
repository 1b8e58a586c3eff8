#pragma once
// Where things are in a recording: DIR/<episode>/{log.csv, meta.json, images/<frame>_<camera>.png},
// DIR/campaign.json, and the temporary names that hold an episode until it is complete.
#include <cstdint>
#include <string>
#include <string_view>

namespace e2e::data {

inline constexpr std::string_view kLogFile = "log.csv";
inline constexpr std::string_view kMetaFile = "meta.json";
inline constexpr std::string_view kImagesDir = "images";
inline constexpr std::string_view kCampaignFile = "campaign.json";
// An episode folder being written; never read as data, deleted when a campaign resumes.
inline constexpr std::string_view kTempPrefix = ".tmp-";

// "images/000042_center.png": frame numbers are zero-padded so that names sort by time.
std::string image_file(std::int64_t frame, std::string_view camera);

}  // namespace e2e::data
