// Use after destroy, as a careless caller would commit it through libe2edrive.so: for each handle
// type, destroying twice and using after destroy is E2E_ERR_INVALID_ARG naming the function and
// the type, as is a pointer the library never made; NULL destroy stays a no-op; and different
// worlds are still used from several threads at once. The checks exist only in builds with
// E2E_CHECK_HANDLES (Debug, sanitizer): elsewhere a bad handle is undefined behaviour
// (e2e_base.h), and these tests skip.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "e2e/e2e.h"

#ifndef E2E_CHECK_HANDLES
#define E2E_CHECK_HANDLES 0
#endif

namespace {

namespace fs = std::filesystem;

const char* kTinyModel =
    "image 12x16x3\n"
    "input measurements 3\n"
    "input hlc 4\n"
    "normalise\n"
    "conv 4 3x3 stride=2 relu\n"
    "flatten\n"
    "concat measurements hlc\n"
    "dense 8 relu\n"
    "dense 3\n";

std::string address_of(const void* p) {
  char s[2 * sizeof(void*) + 8];
  std::snprintf(s, sizeof s, "%p", p);  // as the library prints it
  return s;
}

// The whole message of a handle that is not live: which call, which argument, which type, why.
std::string not_live(const std::string& function, const std::string& arg, const void* p,
                     const std::string& type) {
  return function + ": " + arg + " " + address_of(p) + " is not a live " + type +
         " (destroyed already, or not made by this library)";
}

#define EXPECT_NOT_LIVE(call, function, arg, p, type)                           \
  do {                                                                          \
    EXPECT_EQ((call), E2E_ERR_INVALID_ARG);                                     \
    EXPECT_EQ(std::string(e2e_last_error()), not_live(function, arg, p, type)); \
  } while (0)

e2e_world_params_t town2(uint64_t seed) {
  e2e_world_params_t p;
  EXPECT_EQ(e2e_world_default_params(&p), E2E_OK);
  p.town = "town2";
  p.vehicles = 2;
  p.seed = seed;
  p.time_limit_s = 30.0;
  return p;
}

uint64_t step_of(const e2e_world_t* w) {
  e2e_measurements_t m;
  m.struct_size = sizeof m;
  EXPECT_EQ(e2e_world_get_measurements(w, &m), E2E_OK) << e2e_last_error();
  return m.step;
}

class HandleChecks : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!E2E_CHECK_HANDLES)
      GTEST_SKIP() << "built without E2E_CHECK_HANDLES (a Release build): handles are not "
                      "checked there, a bad one is undefined behaviour (e2e_base.h)";
  }
};

}  // namespace

// Valid in every build: destroying NULL does nothing and succeeds.
TEST(HandleChecksNull, DestroyingNullIsANoOp) {
  EXPECT_EQ(e2e_world_destroy(nullptr), E2E_OK);
  EXPECT_EQ(e2e_map_destroy(nullptr), E2E_OK);
  EXPECT_EQ(e2e_route_destroy(nullptr), E2E_OK);
  EXPECT_EQ(e2e_route_follower_destroy(nullptr), E2E_OK);
  EXPECT_EQ(e2e_eval_destroy(nullptr), E2E_OK);
  EXPECT_EQ(e2e_model_destroy(nullptr), E2E_OK);
  EXPECT_EQ(e2e_dataset_destroy(nullptr), E2E_OK);
  EXPECT_STREQ(e2e_last_error(), "");
}

TEST_F(HandleChecks, WorldDestroyedTwiceOrUsedAfterDestroy) {
  e2e_world_t* w = nullptr;
  ASSERT_EQ(e2e_world_create(&w), E2E_OK);
  const e2e_world_params_t p = town2(1);
  ASSERT_EQ(e2e_world_reset(w, &p), E2E_OK) << e2e_last_error();
  ASSERT_EQ(e2e_world_destroy(w), E2E_OK);
  EXPECT_NOT_LIVE(e2e_world_destroy(w), "e2e_world_destroy", "world", w, "e2e_world_t");
  e2e_control_t c{};
  EXPECT_NOT_LIVE(e2e_world_step(w, &c), "e2e_world_step", "world", w, "e2e_world_t");
  EXPECT_NOT_LIVE(e2e_world_reset(w, &p), "e2e_world_reset", "world", w, "e2e_world_t");
  e2e_measurements_t m;
  m.struct_size = sizeof m;
  EXPECT_NOT_LIVE(e2e_world_get_measurements(w, &m), "e2e_world_get_measurements", "world", w,
                  "e2e_world_t");
  // Even a size query, which would not touch the world, refuses it.
  size_t needed = 0;
  EXPECT_NOT_LIVE(e2e_world_observation(w, nullptr, 0, &needed), "e2e_world_observation", "world",
                  w, "e2e_world_t");
  int32_t count = 0;
  EXPECT_NOT_LIVE(e2e_world_camera_layout(w, &count, nullptr, nullptr, nullptr),
                  "e2e_world_camera_layout", "world", w, "e2e_world_t");
  size_t n = 0;
  EXPECT_NOT_LIVE(e2e_world_vehicles(w, nullptr, 0, &n), "e2e_world_vehicles", "world", w,
                  "e2e_world_t");
}

TEST_F(HandleChecks, StepManyRefusesADeadWorldBeforeSteppingAnyOther) {
  e2e_world_t* live = nullptr;
  e2e_world_t* dead = nullptr;
  ASSERT_EQ(e2e_world_create(&live), E2E_OK);
  ASSERT_EQ(e2e_world_create(&dead), E2E_OK);
  const e2e_world_params_t p = town2(2);
  ASSERT_EQ(e2e_world_reset(live, &p), E2E_OK) << e2e_last_error();
  ASSERT_EQ(e2e_world_reset(dead, &p), E2E_OK) << e2e_last_error();
  ASSERT_EQ(e2e_world_destroy(dead), E2E_OK);
  e2e_world_t* worlds[] = {live, dead};
  EXPECT_NOT_LIVE(e2e_world_step_many(worlds, nullptr, 2, nullptr), "e2e_world_step_many",
                  "worlds[1]", dead, "e2e_world_t");
  EXPECT_EQ(step_of(live), 0u);  // the live one was not stepped either
  ASSERT_EQ(e2e_world_step_many(worlds, nullptr, 1, nullptr), E2E_OK) << e2e_last_error();
  EXPECT_EQ(step_of(live), 1u);
  EXPECT_EQ(e2e_world_destroy(live), E2E_OK);
}

TEST_F(HandleChecks, MapRouteAndFollowerDestroyedTwiceOrUsedAfterDestroy) {
  e2e_map_t* map = nullptr;
  ASSERT_EQ(e2e_map_load("town2", &map), E2E_OK) << e2e_last_error();
  e2e_route_t* route = nullptr;
  ASSERT_EQ(e2e_route_default(map, &route), E2E_OK) << e2e_last_error();
  e2e_route_follower_t* follower = nullptr;
  ASSERT_EQ(e2e_route_follower_create(route, nullptr, &follower), E2E_OK) << e2e_last_error();

  ASSERT_EQ(e2e_route_follower_destroy(follower), E2E_OK);
  EXPECT_NOT_LIVE(e2e_route_follower_destroy(follower), "e2e_route_follower_destroy", "follower",
                  follower, "e2e_route_follower_t");
  e2e_route_state_t st;
  st.struct_size = sizeof st;
  EXPECT_NOT_LIVE(e2e_route_follower_update(follower, 0, 0, 0, &st), "e2e_route_follower_update",
                  "follower", follower, "e2e_route_follower_t");

  // A route outlives its map (it shares the network), so the map goes first here.
  ASSERT_EQ(e2e_map_destroy(map), E2E_OK);
  EXPECT_NOT_LIVE(e2e_map_destroy(map), "e2e_map_destroy", "map", map, "e2e_map_t");
  e2e_map_info_t info;
  info.struct_size = sizeof info;
  EXPECT_NOT_LIVE(e2e_map_get_info(map, &info), "e2e_map_get_info", "map", map, "e2e_map_t");
  e2e_route_t* other = nullptr;
  EXPECT_NOT_LIVE(e2e_route_default(map, &other), "e2e_route_default", "map", map, "e2e_map_t");
  EXPECT_EQ(other, nullptr);
  size_t needed = 0;
  EXPECT_NOT_LIVE(e2e_map_warning(map, 0, nullptr, 0, &needed), "e2e_map_warning", "map", map,
                  "e2e_map_t");
  double length = 0;
  EXPECT_EQ(e2e_route_length(route, &length), E2E_OK) << e2e_last_error();
  EXPECT_GT(length, 0.0);

  ASSERT_EQ(e2e_route_destroy(route), E2E_OK);
  EXPECT_NOT_LIVE(e2e_route_destroy(route), "e2e_route_destroy", "route", route, "e2e_route_t");
  EXPECT_NOT_LIVE(e2e_route_length(route, &length), "e2e_route_length", "route", route,
                  "e2e_route_t");
  EXPECT_NOT_LIVE(e2e_route_follower_create(route, nullptr, &follower), "e2e_route_follower_create",
                  "route", route, "e2e_route_t");
}

TEST_F(HandleChecks, AnOptionalHandleIsCheckedWhenGiven) {
  e2e_map_t* map = nullptr;
  ASSERT_EQ(e2e_map_load("town2", &map), E2E_OK) << e2e_last_error();
  e2e_route_t* route = nullptr;
  ASSERT_EQ(e2e_route_default(map, &route), E2E_OK) << e2e_last_error();
  ASSERT_EQ(e2e_route_destroy(route), E2E_OK);
  const fs::path png =
      fs::path(::testing::TempDir()) / ("e2e_handle_checks_" + std::to_string(getpid()) + ".png");
  EXPECT_NOT_LIVE(e2e_map_draw_png(map, route, nullptr, png.c_str()), "e2e_map_draw_png", "route",
                  route, "e2e_route_t");
  EXPECT_FALSE(fs::exists(png));
  EXPECT_EQ(e2e_map_destroy(map), E2E_OK);
}

TEST_F(HandleChecks, ModelDestroyedTwiceOrUsedAfterDestroy) {
  e2e_model_params_t p;
  ASSERT_EQ(e2e_model_default_params(&p), E2E_OK);
  p.threads = 1;
  e2e_model_t* m = nullptr;
  ASSERT_EQ(e2e_model_create(kTinyModel, &p, &m), E2E_OK) << e2e_last_error();
  ASSERT_EQ(e2e_model_destroy(m), E2E_OK);
  EXPECT_NOT_LIVE(e2e_model_destroy(m), "e2e_model_destroy", "model", m, "e2e_model_t");
  e2e_model_info_t info;
  info.struct_size = sizeof info;
  EXPECT_NOT_LIVE(e2e_model_get_info(m, &info), "e2e_model_get_info", "model", m, "e2e_model_t");
  size_t images = 0;
  EXPECT_NOT_LIVE(e2e_model_input_sizes(m, 1, &images, nullptr, nullptr), "e2e_model_input_sizes",
                  "model", m, "e2e_model_t");
  EXPECT_NOT_LIVE(e2e_model_set_profiling(m, 1), "e2e_model_set_profiling", "model", m,
                  "e2e_model_t");
  EXPECT_NOT_LIVE(e2e_model_save(m, "/nonexistent/m.ckpt"), "e2e_model_save", "model", m,
                  "e2e_model_t");
}

TEST_F(HandleChecks, EvalDestroyedTwiceOrUsedAfterDestroy) {
  e2e_eval_params_t p;
  ASSERT_EQ(e2e_eval_default_params(&p), E2E_OK);
  p.runs = 1;
  p.vehicles = 0;
  p.time_limit_s = 1.0;
  p.model_threads = 1;
  e2e_eval_t* eval = nullptr;
  ASSERT_EQ(e2e_eval_run(&p, &eval), E2E_OK) << e2e_last_error();
  ASSERT_EQ(e2e_eval_destroy(eval), E2E_OK);
  EXPECT_NOT_LIVE(e2e_eval_destroy(eval), "e2e_eval_destroy", "eval", eval, "e2e_eval_t");
  e2e_eval_summary_t s;
  s.struct_size = sizeof s;
  EXPECT_NOT_LIVE(e2e_eval_get_summary(eval, &s), "e2e_eval_get_summary", "eval", eval,
                  "e2e_eval_t");
  size_t needed = 0;
  EXPECT_NOT_LIVE(e2e_eval_get_trajectory(eval, 0, nullptr, 0, &needed), "e2e_eval_get_trajectory",
                  "eval", eval, "e2e_eval_t");
}

TEST_F(HandleChecks, DatasetDestroyedTwiceOrUsedAfterDestroy) {
  // The smallest campaign that prepares into a set: a few town2 frames.
  const fs::path root =
      fs::path(::testing::TempDir()) / ("e2e_handle_checks_" + std::to_string(getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const std::string rec = (root / "rec").string(), set = (root / "set").string();
  e2e_collect_params_t c;
  ASSERT_EQ(e2e_collect_default_params(&c), E2E_OK);
  c.town = "town2";
  c.observations = 20;
  c.episode_frames = 10;
  c.jobs = 1;
  c.seed = 5;
  c.out = rec.c_str();
  e2e_collect_result_t r;
  r.struct_size = sizeof r;
  ASSERT_EQ(e2e_collect_run(&c, &r), E2E_OK) << e2e_last_error();
  e2e_prepare_params_t pp;
  ASSERT_EQ(e2e_prepare_default_params(&pp), E2E_OK);
  pp.out = set.c_str();
  pp.stationary_keep = 1.0;
  pp.small_steer_keep = 1.0;
  size_t needed = 0;
  ASSERT_EQ(e2e_prepare_run(rec.c_str(), &pp, nullptr, 0, &needed), E2E_OK) << e2e_last_error();

  e2e_dataset_params_t dp;
  ASSERT_EQ(e2e_dataset_default_params(&dp), E2E_OK);
  dp.batch_size = 2;
  dp.threads = 1;
  e2e_dataset_t* ds = nullptr;
  ASSERT_EQ(e2e_dataset_create(set.c_str(), &dp, &ds), E2E_OK) << e2e_last_error();
  ASSERT_EQ(e2e_dataset_destroy(ds), E2E_OK);
  EXPECT_NOT_LIVE(e2e_dataset_destroy(ds), "e2e_dataset_destroy", "dataset", ds, "e2e_dataset_t");
  e2e_dataset_info_t info;
  info.struct_size = sizeof info;
  EXPECT_NOT_LIVE(e2e_dataset_get_info(ds, &info), "e2e_dataset_get_info", "dataset", ds,
                  "e2e_dataset_t");
  uint8_t images[1];
  float measurements[1], targets[1];
  int32_t hlc[1], count = 0;
  EXPECT_NOT_LIVE(
      e2e_dataset_next(ds, images, 1, measurements, 1, hlc, 1, targets, 1, &count, nullptr),
      "e2e_dataset_next", "dataset", ds, "e2e_dataset_t");
  fs::remove_all(root);
}

// An address the library never returned (a local here; a stray or uninitialised pointer in a
// real caller) is refused by every function, and a destroy frees nothing.
TEST_F(HandleChecks, APointerTheLibraryNeverMadeIsRefused) {
  alignas(64) unsigned char local[256] = {};
  void* fake = local;
  auto* w = static_cast<e2e_world_t*>(fake);
  EXPECT_NOT_LIVE(e2e_world_destroy(w), "e2e_world_destroy", "world", fake, "e2e_world_t");
  e2e_control_t c{};
  EXPECT_NOT_LIVE(e2e_world_step(w, &c), "e2e_world_step", "world", fake, "e2e_world_t");
  e2e_world_t* worlds[] = {w};
  EXPECT_NOT_LIVE(e2e_world_step_many(worlds, nullptr, 1, nullptr), "e2e_world_step_many",
                  "worlds[0]", fake, "e2e_world_t");
  EXPECT_NOT_LIVE(e2e_map_destroy(static_cast<e2e_map_t*>(fake)), "e2e_map_destroy", "map", fake,
                  "e2e_map_t");
  EXPECT_NOT_LIVE(e2e_route_destroy(static_cast<e2e_route_t*>(fake)), "e2e_route_destroy", "route",
                  fake, "e2e_route_t");
  EXPECT_NOT_LIVE(e2e_route_follower_destroy(static_cast<e2e_route_follower_t*>(fake)),
                  "e2e_route_follower_destroy", "follower", fake, "e2e_route_follower_t");
  EXPECT_NOT_LIVE(e2e_eval_destroy(static_cast<e2e_eval_t*>(fake)), "e2e_eval_destroy", "eval",
                  fake, "e2e_eval_t");
  EXPECT_NOT_LIVE(e2e_model_destroy(static_cast<e2e_model_t*>(fake)), "e2e_model_destroy", "model",
                  fake, "e2e_model_t");
  EXPECT_NOT_LIVE(e2e_dataset_destroy(static_cast<e2e_dataset_t*>(fake)), "e2e_dataset_destroy",
                  "dataset", fake, "e2e_dataset_t");
  for (unsigned char b : local) ASSERT_EQ(b, 0);  // nothing was written through it
}

// Through an FFI every handle is a void*: one type passed for another is named as such.
TEST_F(HandleChecks, AHandleOfAnotherTypeIsRefusedAndKept) {
  e2e_map_t* map = nullptr;
  ASSERT_EQ(e2e_map_load("town2", &map), E2E_OK) << e2e_last_error();
  void* p = map;
  EXPECT_EQ(e2e_route_destroy(static_cast<e2e_route_t*>(p)), E2E_ERR_INVALID_ARG);
  EXPECT_EQ(std::string(e2e_last_error()), "e2e_route_destroy: route " + address_of(p) +
                                               " is not a live e2e_route_t (it is a live "
                                               "e2e_map_t)");
  double length = 0;
  EXPECT_EQ(e2e_route_length(static_cast<e2e_route_t*>(p), &length), E2E_ERR_INVALID_ARG);
  // The map was neither freed nor forgotten.
  e2e_map_info_t info;
  info.struct_size = sizeof info;
  EXPECT_EQ(e2e_map_get_info(map, &info), E2E_OK) << e2e_last_error();
  EXPECT_EQ(e2e_map_destroy(map), E2E_OK);
}

// The registry locks its lookups only: two threads step their own worlds at once, while a third
// creates and destroys handles, and each world ends where the same episode alone ends.
TEST_F(HandleChecks, DifferentWorldsAreUsedFromTwoThreadsAtOnce) {
  constexpr int kSteps = 40;
  const auto drive = [](e2e_world_t* w, uint64_t* hash) {
    for (int i = 0; i < kSteps; ++i) {
      ASSERT_EQ(e2e_world_step_expert(w, nullptr, nullptr), E2E_OK) << e2e_last_error();
      float obs[E2E_OBS_SIZE];
      size_t needed = 0;
      ASSERT_EQ(e2e_world_observation(w, obs, E2E_OBS_SIZE, &needed), E2E_OK) << e2e_last_error();
      ASSERT_EQ(step_of(w), static_cast<uint64_t>(i + 1));
    }
    ASSERT_EQ(e2e_world_state_hash(w, hash), E2E_OK) << e2e_last_error();
  };
  const e2e_world_params_t p = town2(7);
  e2e_world_t* alone = nullptr;
  ASSERT_EQ(e2e_world_create(&alone), E2E_OK);
  ASSERT_EQ(e2e_world_reset(alone, &p), E2E_OK) << e2e_last_error();
  uint64_t expected = 0;
  drive(alone, &expected);
  ASSERT_EQ(e2e_world_destroy(alone), E2E_OK);

  e2e_world_t* worlds[2] = {nullptr, nullptr};
  for (e2e_world_t*& w : worlds) {
    ASSERT_EQ(e2e_world_create(&w), E2E_OK);
    ASSERT_EQ(e2e_world_reset(w, &p), E2E_OK) << e2e_last_error();
  }
  std::atomic<bool> stop{false};
  std::atomic<int> churned{0};
  std::thread churn([&] {
    // A few rounds at least, however soon the stepping threads are done.
    while (!stop.load() || churned.load() < 20) {
      e2e_world_t* w = nullptr;
      if (e2e_world_create(&w) != E2E_OK || e2e_world_destroy(w) != E2E_OK) return;
      churned.fetch_add(1);
    }
  });
  uint64_t hashes[2] = {0, 0};
  std::thread a([&] { drive(worlds[0], &hashes[0]); });
  std::thread b([&] { drive(worlds[1], &hashes[1]); });
  a.join();
  b.join();
  stop.store(true);
  churn.join();
  EXPECT_GT(churned.load(), 0);
  EXPECT_EQ(hashes[0], expected);
  EXPECT_EQ(hashes[1], expected);

  // And step_many's own threads over the same two worlds.
  e2e_step_many_params_t sp;
  ASSERT_EQ(e2e_step_many_default_params(&sp), E2E_OK);
  sp.threads = 2;
  ASSERT_EQ(e2e_world_step_many(worlds, nullptr, 2, &sp), E2E_OK) << e2e_last_error();
  EXPECT_EQ(step_of(worlds[0]), static_cast<uint64_t>(kSteps + 1));
  EXPECT_EQ(step_of(worlds[1]), static_cast<uint64_t>(kSteps + 1));
  for (e2e_world_t* w : worlds) EXPECT_EQ(e2e_world_destroy(w), E2E_OK);
}
