// libFuzzer target: any byte string as a training set's samples.csv/sequences.csv, against a small
// fixed recording (two episodes, two cameras, ten frames each), strict and with skip_bad. The only
// acceptable failure is e2e::Error; anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/base/error.hpp"
#include "core/data/training_index.hpp"

namespace {

// The recording the seed corpus refers to: episodes ep000 and ep001, cameras center and left,
// frames 0, 2, ..., 18 (a frame stride of 2, so odd frames are unknown).
std::vector<e2e::data::EpisodeRecord> make_episodes() {
  std::vector<e2e::data::EpisodeRecord> episodes(2);
  for (std::size_t e = 0; e < episodes.size(); ++e) {
    episodes[e].name = "ep00" + std::to_string(e);
    for (const char* name : {"center", "left"}) {
      e2e::render::CameraSpec cam;
      cam.name = name;
      episodes[e].meta.cameras.push_back(cam);
    }
    for (int f = 0; f < 10; ++f) {
      e2e::data::LogRow row;
      row.frame = 2 * f;
      episodes[e].rows.push_back(row);
    }
  }
  return episodes;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<e2e::data::EpisodeRecord> episodes = make_episodes();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (bool skip_bad : {false, true}) {
    try {
      e2e::data::BadDataReport report;
      const auto items =
          e2e::data::parse_index_csv(text, "fuzz/samples.csv", episodes, skip_bad, report);
      // What was read must write back (index_csv indexes episodes, cameras and rows by it).
      e2e::data::index_csv(items, episodes);
    } catch (const e2e::Error&) {
    }
  }
  return 0;
}
