// libFuzzer target: a prepared training set read back (load_training_set: set.json, samples.csv,
// sequences.csv, and the recording set.json's "source" names), fed through a temporary set
// folder beside a small fixed recording (rec/ep000: two 200x88 cameras, three frames). The input
// is set.json's bytes, then optionally the line "--samples.csv--" and samples.csv's bytes, then
// optionally "--sequences.csv--" and sequences.csv's; a file the input leaves out is a valid one
// of that recording. Read strict and with skip_bad. The only acceptable failure is e2e::Error.
//
// set.json's "source" and "source_absolute" send the reader to other folders: an input whose
// paths lead to a file or folder out of the scratch folder (absolute, or through "..") or hold a
// NUL byte is not run, so the fuzzer never reads the machine's folders.
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "core/base/error.hpp"
#include "core/data/json_text.hpp"
#include "core/data/training_set.hpp"

namespace {

namespace fs = std::filesystem;

constexpr std::string_view kSamplesSeparator = "\n--samples.csv--\n";
constexpr std::string_view kSequencesSeparator = "\n--sequences.csv--\n";

constexpr std::string_view kMeta =
    R"({"seed": 3, "campaign_seed": 7, "index": 0, "town": "Town01", "weather": "ClearNoon", )"
    R"("vehicles": 10, "noise": true, "recovery": "none", "frame_stride": 2, "control_dt": 0.05, )"
    R"("cameras": [{"name": "center", "x": 1.5, "y": 0, "z": 1.4, "yaw_deg": 0, "pitch_deg": -5, )"
    R"("roll_deg": 0, "fov_deg": 90, "width": 200, "height": 88}, {"name": "left", "x": 1.5, )"
    R"("y": -0.5, "z": 1.4, "yaw_deg": -30, "pitch_deg": -5, "roll_deg": 0, "fov_deg": 90, )"
    R"("width": 200, "height": 88}], "software_version": "0.2.0", "frames": 3, )"
    R"("end": "completed"})"
    "\n";
constexpr std::string_view kLog =
    "frame,time_s,town,weather,steer,throttle,brake,speed_kmh,speed_limit_kmh,traffic_light,hlc,"
    "noise_active,recovery,x,y,yaw,lane_offset_m,route_progress,light_distance_m\n"
    "0,0,Town01,ClearNoon,0,0.5,0,0,30,0,0,0,1,92.1,-2.5,1.57,0.01,0,-1\n"
    "2,0.1,Town01,ClearNoon,-0.25,0.75,0,3.6,30,1,2,1,0,92.1,-2.3,1.57,-0.2,0.001,42.5\n"
    "4,0.2,Town01,ClearNoon,1,0,1,7.2,30,3,3,0,0,92.1,-2,1.57,0,0.002,10\n";
constexpr std::string_view kSamples =
    "split,episode,camera,augment,augment_seed,frames,steer,throttle,brake\n"
    "train,ep000,center,0,12345,2,0.25,0.5,0\n"
    "val,ep000,left,1,9,4,-0.1,0,1\n";
constexpr std::string_view kSequences =
    "split,episode,camera,augment,augment_seed,frames,steer,throttle,brake\n"
    "train,ep000,left,0,1,0 2,0.1,0.9,0\n";

void write(const fs::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// One folder per process (libFuzzer's -fork/-jobs run several), removed at exit.
struct Scratch {
  fs::path root = fs::temp_directory_path() / ("e2e-fuzz-set-json-" + std::to_string(getpid()));
  fs::path set = root / "set";
  Scratch() {
    fs::create_directories(root / "rec" / "ep000");
    fs::create_directories(set);
    write(root / "rec" / "ep000" / "meta.json", kMeta);
    write(root / "rec" / "ep000" / "log.csv", kLog);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }

  // Whether `path` (set.json's source or source_absolute) stays inside the scratch folder, or
  // names nothing (the reader then only asks whether it exists).
  bool confines(const std::string& path) const {
    if (path.find('\0') != std::string::npos) return false;
    const fs::path p =
        (fs::path(path).is_absolute() ? fs::path(path) : set / path).lexically_normal();
    const std::string normal = p.string(), inside = root.string();
    if (normal.compare(0, inside.size(), inside) == 0 &&
        (normal.size() == inside.size() || normal[inside.size()] == '/'))
      return true;
    std::error_code ec;
    return !fs::exists(p, ec) && !ec;
  }

  // Whether every path the reader may follow from set.json stays inside.
  bool confines_paths_of(std::string_view set_json) const {
    try {
      const e2e::data::JsonValue v = e2e::data::parse_json(set_json, "fuzz/set.json");
      for (const char* key : {"source", "source_absolute"}) {
        if (!v.has(key)) continue;
        const e2e::data::JsonValue& s = v.at(key, "fuzz");
        if (s.kind == e2e::data::JsonValue::Kind::kString && !confines(s.text)) return false;
      }
    } catch (const e2e::Error&) {
      // Not JSON: the reader stops at set.json.
    }
    return true;
  }
};

// The part of `input` after `separator` up to `next` (or the end); `fallback` without it.
std::string_view part(std::string_view input, std::string_view separator, std::string_view next,
                      std::string_view fallback) {
  const std::size_t at = input.find(separator);
  if (at == std::string_view::npos) return fallback;
  const std::string_view rest = input.substr(at + separator.size());
  return rest.substr(0, next.empty() ? rest.npos : rest.find(next));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Scratch scratch;
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::string_view set_json =
      input.substr(0, std::min(input.find(kSamplesSeparator), input.find(kSequencesSeparator)));
  if (!scratch.confines_paths_of(set_json)) return -1;  // not run, and not kept in the corpus
  write(scratch.set / "set.json", set_json);
  write(scratch.set / "samples.csv", part(input, kSamplesSeparator, kSequencesSeparator, kSamples));
  write(scratch.set / "sequences.csv", part(input, kSequencesSeparator, {}, kSequences));
  for (bool skip_bad : {false, true}) {
    try {
      e2e::data::load_training_set(scratch.set.string(), skip_bad);
    } catch (const e2e::Error&) {
    }
  }
  return 0;
}
