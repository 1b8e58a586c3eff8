#pragma once
// Recordings made without the simulator, for tests of the readers and the preparation: episodes
// with small PNGs of a flat colour per frame and log rows with a chosen spread of steering, speeds,
// HLCs and noise, written in the recorder's layout. Header-only: the test build compiles only the
// *_test.cpp files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "core/base/atomic_file.hpp"
#include "core/base/seeded_random.hpp"
#include "core/data/episode_meta.hpp"
#include "core/data/log_row.hpp"
#include "core/data/recording_layout.hpp"
#include "core/render/camera_rig.hpp"

namespace e2e::data::testing {

struct SyntheticOptions {
  int episodes = 6;
  int frames = 60;
  int width = 40, height = 24;
  double small_steer_share = 0.7;  // frames with |steer| < 0.02
  double stationary_share = 0.1;
  double noisy_share = 0.1;
  // Frames whose expert brakes (brake 0.5 to 1, throttle 0); drawn only when above 0, so that
  // recordings without braking stay as they were.
  double braking_share = 0;
  std::uint64_t seed = 1;
};

namespace fs = std::filesystem;

inline std::string fresh_dir(const std::string& name) {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("e2e_data_" + std::string(info ? info->name() : "x") + "_" +
                                        name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

inline std::string write_synthetic_recording(const std::string& dir,
                                             const SyntheticOptions& o = {}) {
  SeededRandom r(o.seed);
  std::vector<render::CameraSpec> cams = render::paper_camera_rig();
  for (auto& c : cams) {
    c.width = o.width;
    c.height = o.height;
  }
  for (int e = 0; e < o.episodes; ++e) {
    const fs::path ep = fs::path(dir) / ("ep0000" + std::to_string(e));
    fs::create_directories(ep / "images");
    std::string log = std::string(log_header()) + "\n";
    for (int f = 0; f < o.frames; ++f) {
      LogRow row;
      row.frame = f;
      row.time_s = f * 0.05;
      row.town = "town2";
      row.weather = e % 2 ? "CloudyNoon" : "ClearNoon";
      row.steer = r.chance(o.small_steer_share) ? r.uniform(-0.02, 0.02) : r.uniform(-0.6, 0.6);
      row.throttle = r.uniform(0, 1);
      if (o.braking_share > 0 && r.chance(o.braking_share)) {
        row.brake = r.uniform(0.5, 1);
        row.throttle = 0;
      }
      row.speed_kmh = r.chance(o.stationary_share) ? 0.0 : r.uniform(5, 40);
      row.speed_limit_kmh = 30;
      row.traffic_light = static_cast<int>(r.index(4));
      row.light_distance_m = row.traffic_light != 0 ? (f % 30) * 2.0 : -1.0;
      // Follow lane mostly, then junction commands with left twice as common as the others.
      const double h = r.unit();
      row.hlc = h < 0.6 ? 0 : h < 0.8 ? 1 : h < 0.9 ? 2 : 3;
      row.noise_active = r.chance(o.noisy_share);
      row.x = f;
      log += format_log_row(row) + "\n";
      for (const auto& c : cams) {
        const cv::Mat img(o.height, o.width, CV_8UC3,
                          cv::Scalar(40 + e * 20, (f * 7) % 255, c.name == "left" ? 60 : 160));
        cv::imwrite((ep / image_file(f, c.name)).string(), img);
      }
    }
    write_file_atomic((ep / "log.csv").string(), log);
    EpisodeMeta meta;
    meta.seed = 100 + static_cast<std::uint64_t>(e);
    meta.index = e;
    meta.town = "town2";
    meta.weather = e % 2 ? "CloudyNoon" : "ClearNoon";
    meta.cameras = cams;
    meta.software_version = "test";
    meta.frames = o.frames;
    meta.end = "frame_budget";
    write_file_atomic((ep / "meta.json").string(), meta_json(meta));
  }
  return dir;
}

}  // namespace e2e::data::testing
