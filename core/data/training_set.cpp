#include "core/data/training_set.hpp"

#include <filesystem>

#include "core/base/error.hpp"
#include "core/base/file_read.hpp"
#include "core/data/json_text.hpp"

namespace e2e::data {
namespace {

// Whether `path` exists; Error(kIo) when it cannot be told (a name too long, a loop of links),
// which std::filesystem::exists would throw as its own exception.
bool exists(const std::filesystem::path& path, const std::string& what) {
  std::error_code ec;
  const bool there = std::filesystem::exists(path, ec);
  if (ec) fail(ErrorCode::kIo, what + ": " + path.string() + ": " + ec.message());
  return there;
}

// set.json's "source": relative to the set folder (sets made since the recording could move with
// them) or absolute (older sets). A relative one that leads nowhere falls back to
// "source_absolute", for a set moved without its recording.
std::string resolve_source(const JsonValue& json, const std::string& set_dir,
                           const std::string& set_path) {
  namespace fs = std::filesystem;
  const fs::path source(json.at("source", set_path).as_string(set_path + " source"));
  if (source.is_absolute()) return source.string();
  const fs::path beside = (fs::path(set_dir) / source).lexically_normal();
  if (exists(beside, set_path + " source") || !json.has("source_absolute")) return beside.string();
  const std::string absolute =
      json.at("source_absolute", set_path).as_string(set_path + " source_absolute");
  if (exists(absolute, set_path + " source_absolute")) return absolute;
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
  if (!exists(set_path, "the training set"))
    fail(ErrorCode::kIo, set_path + ": missing set.json (make the set with ./e2e prepare)");
  const JsonValue json = parse_json(read_file(set_path), set_path);
  set->source = resolve_source(json, set_dir, set_path);
  // The bounds of a model spec's image and red_light_horizon (model_spec.cpp), which a set's
  // images and horizon feed: a width of 2^32 + 200 must not read as 200, nor a negative horizon
  // go into a checkpoint's spec that no reader would load.
  set->width = json.at("image_width", set_path).as_int_in(set_path + " image_width", 1, 1 << 16);
  set->height = json.at("image_height", set_path).as_int_in(set_path + " image_height", 1, 1 << 16);
  if (json.has("red_light_horizon_m")) {
    const double h =
        json.at("red_light_horizon_m", set_path).as_double(set_path + " red_light_horizon_m");
    if (!(h >= 0.0 && h <= 1000.0))
      fail(ErrorCode::kFormat,
           set_path + " red_light_horizon_m: expected 0 (none) or metres up to 1000, got " +
               json.at("red_light_horizon_m", set_path).text);
    set->red_light_horizon_m = h;
  }
  if (json.has("light_input")) {
    const JsonValue& l = json.at("light_input", set_path);
    if (!nn::parse_light_input(l.as_string(set_path + " light_input"), set->light_input))
      fail(ErrorCode::kFormat,
           set_path + " light_input: expected \"red\" or \"not_green\", got " + l.text);
  }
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
