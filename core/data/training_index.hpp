#pragma once
// The index of a training set: one line per sample (samples.csv) or per CNN-LSTM sequence
// (sequences.csv), pointing at a recording's images by episode, frame and camera, with the
// transform to apply when reading and the (camera-corrected) target.
//   split,episode,camera,augment,augment_seed,frames,steer,throttle,brake
// split is train or val; frames is one frame number for a sample, the sequence's frame numbers
// separated by spaces (oldest first) for a sequence.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/data/recording.hpp"

namespace e2e::data {

inline constexpr std::string_view kSetFile = "set.json";
inline constexpr std::string_view kSamplesFile = "samples.csv";
inline constexpr std::string_view kSequencesFile = "sequences.csv";

struct IndexItem {
  bool train = true;
  int episode = 0;  // into the episode list
  int camera = 0;   // into the episode's meta.cameras
  int augment = 0;  // Augmentation id
  std::uint64_t augment_seed = 0;
  std::vector<std::size_t> rows;  // into the episode's log rows, oldest first
  float steer = 0, throttle = 0, brake = 0;
};

std::string index_csv(const std::vector<IndexItem>& items,
                      const std::vector<EpisodeRecord>& episodes);
// Error(kFormat) "<path>:<line>: ..." for a malformed line, an unknown episode, camera or frame,
// unless skip_bad (then counted as skipped rows).
std::vector<IndexItem> parse_index_csv(std::string_view text, const std::string& path,
                                       const std::vector<EpisodeRecord>& episodes, bool skip_bad,
                                       BadDataReport& report);

}  // namespace e2e::data
