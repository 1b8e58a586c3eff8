// The evaluation part of the C ABI as a C program uses it: defaults of the driver fields,
// trajectories and infraction events with the size-query convention, the trajectory plot, and
// checkpoint agents (one that drives, and bad paths with their status and message).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "e2e/e2e.h"

namespace {

namespace fs = std::filesystem;

std::string last_error() {
  return e2e_last_error();
}

e2e_eval_params_t short_run(const char* agent) {
  e2e_eval_params_t p;
  EXPECT_EQ(e2e_eval_default_params(&p), E2E_OK);
  p.agent = agent;
  p.runs = 1;
  p.vehicles = 0;
  p.time_limit_s = 1.0;
  p.model_threads = 1;
  return p;
}

fs::path temp_dir() {
  const fs::path dir =
      fs::temp_directory_path() /
      ("e2e_capi_eval_" +
       std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// An untrained CNN's checkpoint at `path`: random weights, which do not move the car.
void save_untrained_cnn(const std::string& path) {
  e2e_model_params_t mp;
  ASSERT_EQ(e2e_model_default_params(&mp), E2E_OK);
  mp.threads = 1;
  e2e_model_t* model = nullptr;
  ASSERT_EQ(e2e_model_create("cnn", &mp, &model), E2E_OK) << last_error();
  ASSERT_EQ(e2e_model_save(model, path.c_str()), E2E_OK) << last_error();
  e2e_model_destroy(model);
}

TEST(EvalApi, DriverDefaultsAreThePapers) {
  e2e_eval_params_t p;
  ASSERT_EQ(e2e_eval_default_params(&p), E2E_OK);
  EXPECT_EQ(p.brake_threshold, 0.4);
  EXPECT_EQ(p.sequence_interval, 3);
  EXPECT_EQ(p.model_threads, 0);
}

TEST(EvalApi, TrajectorySizeQueryAndPlot) {
  const e2e_eval_params_t p = short_run("autopilot");
  e2e_eval_t* eval = nullptr;
  ASSERT_EQ(e2e_eval_run(&p, &eval), E2E_OK) << last_error();
  size_t needed = 0;
  ASSERT_EQ(e2e_eval_get_trajectory(eval, 0, nullptr, 0, &needed), E2E_OK);
  EXPECT_EQ(needed, 2u * 3u);  // the start, steps 10 and 20 (the end)
  std::vector<float> xy(needed - 1);
  EXPECT_EQ(e2e_eval_get_trajectory(eval, 0, xy.data(), xy.size(), &needed),
            E2E_ERR_BUFFER_TOO_SMALL);
  EXPECT_EQ(needed, 6u);
  xy.resize(needed);
  ASSERT_EQ(e2e_eval_get_trajectory(eval, 0, xy.data(), xy.size(), &needed), E2E_OK);
  EXPECT_NE(xy[0], 0.0f);
  EXPECT_EQ(e2e_eval_get_trajectory(eval, 1, nullptr, 0, &needed), E2E_ERR_INVALID_ARG);
  EXPECT_EQ(e2e_eval_get_trajectory(eval, 0, nullptr, 0, nullptr), E2E_ERR_INVALID_ARG);

  const fs::path dir = temp_dir();
  const std::string png = (dir / "trajectories.png").string();
  ASSERT_EQ(e2e_eval_draw_trajectories(eval, png.c_str(), 0), E2E_OK) << last_error();
  EXPECT_GT(fs::file_size(png), 1000u);
  EXPECT_EQ(e2e_eval_draw_trajectories(eval, png.c_str(), 50), E2E_ERR_INVALID_ARG);
  EXPECT_EQ(e2e_eval_draw_trajectories(eval, "/nonexistent/dir/t.png", 2), E2E_ERR_IO);
  EXPECT_NE(last_error().find("/nonexistent/dir/t.png"), std::string::npos) << last_error();
  EXPECT_EQ(e2e_eval_draw_trajectories(eval, nullptr, 2), E2E_ERR_INVALID_ARG);
  EXPECT_EQ(e2e_eval_destroy(eval), E2E_OK);
  fs::remove_all(dir);
}

TEST(EvalApi, CheckpointAgentDrivesAndBadPathsAreNamed) {
  const fs::path dir = temp_dir();
  const std::string checkpoint = (dir / "best.e2e").string();
  ASSERT_NO_FATAL_FAILURE(save_untrained_cnn(checkpoint));

  e2e_eval_params_t p = short_run(checkpoint.c_str());
  const std::string video = (dir / "run1.mp4").string();
  p.video_path = video.c_str();
  p.video_pixels_per_m = 1.0;
  e2e_eval_t* eval = nullptr;
  ASSERT_EQ(e2e_eval_run(&p, &eval), E2E_OK) << last_error();
  e2e_eval_summary_t s;
  s.struct_size = sizeof s;
  ASSERT_EQ(e2e_eval_get_summary(eval, &s), E2E_OK);
  EXPECT_EQ(s.runs, 1);
  EXPECT_EQ(s.video_frames, 6);  // the start and every 4th of 20 steps
  e2e_eval_destroy(eval);

  const std::string missing = (dir / "missing.e2e").string();
  p.agent = missing.c_str();
  EXPECT_EQ(e2e_eval_run(&p, &eval), E2E_ERR_IO);
  EXPECT_NE(last_error().find(missing), std::string::npos) << last_error();
  const std::string garbage = (dir / "garbage.e2e").string();
  std::ofstream(garbage) << "garbage";
  p.agent = garbage.c_str();
  EXPECT_EQ(e2e_eval_run(&p, &eval), E2E_ERR_FORMAT);
  EXPECT_NE(last_error().find(garbage), std::string::npos) << last_error();
  p.agent = checkpoint.c_str();
  p.sequence_interval = 0;
  EXPECT_EQ(e2e_eval_run(&p, &eval), E2E_ERR_INVALID_ARG);
  p.sequence_interval = 3;
  p.model_threads = -1;
  EXPECT_EQ(e2e_eval_run(&p, &eval), E2E_ERR_INVALID_ARG);
  EXPECT_EQ(eval, nullptr);
  fs::remove_all(dir);
}

// A run's events are its infraction counts one by one, with the size-query and short-buffer rules
// of e2e_base.h. (An untrained model does not move: the run has no event; the Python test
// bindings_tests/test_evaluate_cli.py drives one that steers off the road.)
TEST(EvalApi, EventsAreTheRunsInfractionsOneByOne) {
  const fs::path dir = temp_dir();
  const std::string checkpoint = (dir / "best.e2e").string();
  ASSERT_NO_FATAL_FAILURE(save_untrained_cnn(checkpoint));

  e2e_eval_params_t p = short_run(checkpoint.c_str());
  p.time_limit_s = 3.0;
  e2e_eval_t* eval = nullptr;
  ASSERT_EQ(e2e_eval_run(&p, &eval), E2E_OK) << last_error();
  e2e_eval_run_result_t r;
  r.struct_size = sizeof r;
  ASSERT_EQ(e2e_eval_get_run(eval, 0, &r), E2E_OK);
  size_t n = 0;
  ASSERT_EQ(e2e_eval_get_events(eval, 0, 0, nullptr, 0, &n), E2E_OK) << last_error();
  std::vector<e2e_infraction_event_t> events(n + 1);
  if (n > 0) {
    EXPECT_EQ(e2e_eval_get_events(eval, 0, 0, events.data(), n - 1, &n), E2E_ERR_BUFFER_TOO_SMALL);
  }
  ASSERT_EQ(e2e_eval_get_events(eval, 0, 0, events.data(), events.size(), &n), E2E_OK);
  events.resize(n);
  std::array<int, E2E_INFRACTION_KIND_CAPACITY> by_kind{};
  double last_time = 0;
  for (const e2e_infraction_event_t& e : events) {
    ASSERT_GE(e.kind, 0);
    ASSERT_LT(e.kind, E2E_INFRACTION_KIND_CAPACITY);
    ++by_kind[static_cast<size_t>(e.kind)];
    EXPECT_GE(e.time_s, last_time);  // in order
    EXPECT_LE(e.time_s, r.duration_s);
    last_time = e.time_s;
  }
  for (size_t k = 0; k < by_kind.size(); ++k) EXPECT_EQ(by_kind[k], r.infractions[k]) << k;
  // From an index on; past the end: none.
  size_t rest = 0;
  ASSERT_EQ(e2e_eval_get_events(eval, 0, 1, nullptr, 0, &rest), E2E_OK);
  EXPECT_EQ(rest, n > 0 ? n - 1 : 0);
  ASSERT_EQ(e2e_eval_get_events(eval, 0, n + 5, nullptr, 0, &rest), E2E_OK);
  EXPECT_EQ(rest, 0u);
  EXPECT_EQ(e2e_eval_get_events(eval, 1, 0, nullptr, 0, &rest), E2E_ERR_INVALID_ARG);
  EXPECT_EQ(e2e_eval_get_events(eval, 0, 0, nullptr, 0, nullptr), E2E_ERR_INVALID_ARG);
  e2e_eval_destroy(eval);
  fs::remove_all(dir);
}

}  // namespace
