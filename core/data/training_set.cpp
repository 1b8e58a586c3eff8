#include "core/data/training_set.hpp"

#include <filesystem>

#include "core/base/error.hpp"
#include "core/base/file_read.hpp"
#include "core/data/json_text.hpp"

namespace e2e::data {
namespace {

// set.json's "source": relative to the set folder (sets made since the recording could move with
// them) or absolute (older sets). A relative one that leads nowhere falls back to
// "source_absolute", for a set moved without its recording.
std::string resolve_source(const JsonValue& json, const std::string& set_dir,
                           const std::string& set_path) {
  namespace fs = std::filesystem;
  const fs::path source(json.at("source", set_path).as_string(set_path + " source"));
  if (source.is_absolute()) return source.string();
  const fs::path beside = (fs::path(set_dir) / source).lexically_normal();
  if (fs::exists(beside) || !json.has("source_absolute")) return beside.string();
  const std::string absolute =
      json.at("source_absolute", set_path).as_string(set_path + " source_absolute");
  if (fs::exists(absolute)) return absolute;
  fail(ErrorCode::kIo, set_path + ": the recording is missing: neither " + beside.string() +
                           " (source, relative to the set) nor " + absolute +
                           " (source_absolute) exists");
}

}  // namespace

std::shared_ptr<TrainingSet> load_training_set(const std::string& set_dir, bool skip_bad) {
  namespace fs = std::filesystem;
  auto set = std::make_shared<TrainingSet>();
  set->dir = set_dir;
  const std::string set_path = (fs::path(set_dir) / kSetFile).string();
  if (!fs::exists(set_path))
    fail(ErrorCode::kIo, set_path + ": missing set.json (make the set with ./e2e prepare)");
  const JsonValue json = parse_json(read_file(set_path), set_path);
  set->source = resolve_source(json, set_dir, set_path);
  set->width = static_cast<int>(json.at("image_width", set_path).as_int(set_path));
  set->height = static_cast<int>(json.at("image_height", set_path).as_int(set_path));
  if (json.has("red_light_horizon_m"))
    set->red_light_horizon_m =
        json.at("red_light_horizon_m", set_path).as_double(set_path + " red_light_horizon_m");
  RecordingOptions ro;
  ro.skip_bad = skip_bad;
  set->episodes = load_recording(set->source, ro, set->bad);
  for (const EpisodeRecord& ep : set->episodes)
    for (const render::CameraSpec& cam : ep.meta.cameras)
      if (cam.width != set->width || cam.height != set->height)
        fail(ErrorCode::kFormat, ep.dir + "/meta.json: camera " + cam.name + " is " +
                                     std::to_string(cam.width) + "x" + std::to_string(cam.height) +
                                     ", the set's images are " + std::to_string(set->width) + "x" +
                                     std::to_string(set->height));
  const std::string samples = (fs::path(set_dir) / kSamplesFile).string();
  const std::string sequences = (fs::path(set_dir) / kSequencesFile).string();
  set->samples = parse_index_csv(read_file(samples), samples, set->episodes, skip_bad, set->bad);
  set->sequences =
      parse_index_csv(read_file(sequences), sequences, set->episodes, skip_bad, set->bad);
  return set;
}

}  // namespace e2e::data
