#include "core/data/episode_meta.hpp"

#include <filesystem>

#include "core/base/error.hpp"
#include "core/base/file_read.hpp"
#include "core/data/json_text.hpp"

namespace e2e::data {

std::string meta_json(const EpisodeMeta& m) {
  std::string cameras = "[";
  for (const render::CameraSpec& c : m.cameras) {
    if (cameras.size() > 1) cameras += ", ";
    cameras += JsonObject()
                   .add("name", c.name)
                   .add("x", c.x)
                   .add("y", c.y)
                   .add("z", c.z)
                   .add("yaw_deg", c.yaw_deg)
                   .add("pitch_deg", c.pitch_deg)
                   .add("roll_deg", c.roll_deg)
                   .add("fov_deg", c.fov_deg)
                   .add("width", c.width)
                   .add("height", c.height)
                   .str();
  }
  cameras += "]";
  JsonObject o;
  o.add("seed", m.seed)
      .add("campaign_seed", m.campaign_seed)
      .add("index", m.index)
      .add("town", m.town)
      .add("weather", m.weather)
      .add("vehicles", m.vehicles)
      .add("noise", m.noise)
      .add("recovery", m.recovery)
      .add("frame_stride", m.frame_stride)
      .add("control_dt", m.control_dt)
      .add_raw("cameras", cameras)
      .add("software_version", m.software_version)
      .add("frames", m.frames)
      .add("end", m.end);
  if (m.learner_share >= 0) o.add("learner_share", m.learner_share);
  return o.str() + "\n";
}

EpisodeMeta read_meta(const std::string& path) {
  if (!std::filesystem::exists(path)) fail(ErrorCode::kIo, path + ": missing meta.json");
  const JsonValue v = parse_json(read_file(path), path);
  EpisodeMeta m;
  m.seed = v.at("seed", path).as_uint64(path + " seed");
  m.campaign_seed = v.at("campaign_seed", path).as_uint64(path + " campaign_seed");
  m.index = static_cast<int>(v.at("index", path).as_int(path + " index"));
  m.town = v.at("town", path).as_string(path + " town");
  m.weather = v.at("weather", path).as_string(path + " weather");
  m.vehicles = static_cast<int>(v.at("vehicles", path).as_int(path + " vehicles"));
  m.noise = v.at("noise", path).boolean;
  m.recovery = v.at("recovery", path).as_string(path + " recovery");
  m.frame_stride = static_cast<int>(v.at("frame_stride", path).as_int(path + " frame_stride"));
  m.control_dt = v.at("control_dt", path).as_double(path + " control_dt");
  for (const JsonValue& c : v.at("cameras", path).items) {
    render::CameraSpec s;
    s.name = c.at("name", path).as_string(path + " cameras.name");
    // As a set's image size (training_set.cpp): 2^32 + 200 must not read as 200.
    s.width = c.at("width", path).as_int_in(path + " cameras.width", 1, 1 << 16);
    s.height = c.at("height", path).as_int_in(path + " cameras.height", 1, 1 << 16);
    m.cameras.push_back(s);
  }
  m.software_version = v.at("software_version", path).as_string(path + " software_version");
  m.frames = v.at("frames", path).as_int(path + " frames");
  m.end = v.at("end", path).as_string(path + " end");
  if (v.has("learner_share"))
    m.learner_share = v.at("learner_share", path).as_double(path + " learner_share");
  if (m.cameras.empty()) fail(ErrorCode::kFormat, path + ": no cameras");
  return m;
}

}  // namespace e2e::data
