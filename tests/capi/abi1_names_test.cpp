// The names ABI 2 renamed stay exported as aliases for the whole of ABI 2: each gives what its new
// name gives (a caller built against ABI 1's headers keeps linking and working).
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "e2e/e2e.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"

namespace {

TEST(Abi1Names, DefaultParamsAliasesFillTheSameDefaults) {
  e2e_draw_params_t old_draw{};
  e2e_map_draw_params_t new_draw{};
  ASSERT_EQ(e2e_draw_default_params(&old_draw), E2E_OK);
  ASSERT_EQ(e2e_map_draw_default_params(&new_draw), E2E_OK);
  EXPECT_EQ(old_draw.struct_size, new_draw.struct_size);
  EXPECT_EQ(old_draw.pixels_per_m, new_draw.pixels_per_m);
  EXPECT_EQ(old_draw.show_lights, new_draw.show_lights);
  e2e_draw_params_t sized{};
  ASSERT_EQ(e2e_draw_default_params_sized(&sized, sizeof sized), E2E_OK);
  EXPECT_EQ(sized.pixels_per_m, new_draw.pixels_per_m);

  e2e_follower_params_t old_follow{};
  e2e_route_follower_params_t new_follow{};
  ASSERT_EQ(e2e_follower_default_params(&old_follow), E2E_OK);
  ASSERT_EQ(e2e_route_follower_default_params(&new_follow), E2E_OK);
  EXPECT_EQ(old_follow.command_distance_m, new_follow.command_distance_m);
  EXPECT_EQ(old_follow.max_deviation_m, new_follow.max_deviation_m);
  ASSERT_EQ(e2e_follower_default_params_sized(&old_follow, sizeof old_follow), E2E_OK);
  EXPECT_EQ(old_follow.max_deviation_m, new_follow.max_deviation_m);
}

TEST(Abi1Names, FunctionAliasesGiveWhatTheNewNamesGive) {
  EXPECT_EQ(std::string(e2e_nn_isa_name()), std::string(e2e_model_isa_name()));
  std::uint64_t a = 0, b = 0;
  ASSERT_EQ(e2e_seed_next(7, &a), E2E_OK);
  ASSERT_EQ(e2e_world_next_seed(7, &b), E2E_OK);
  EXPECT_EQ(a, b);
  std::vector<float> lo1(E2E_OBS_SIZE), hi1(E2E_OBS_SIZE), lo2(E2E_OBS_SIZE), hi2(E2E_OBS_SIZE);
  ASSERT_EQ(e2e_observation_bounds(lo1.data(), hi1.data(), lo1.size(), nullptr), E2E_OK);
  ASSERT_EQ(e2e_world_observation_bounds(lo2.data(), hi2.data(), lo2.size(), nullptr), E2E_OK);
  EXPECT_EQ(lo1, lo2);
  EXPECT_EQ(hi1, hi2);
  // The dataset alias opens like the new name: the same error for a missing set.
  e2e_dataset_t* ds = nullptr;
  const e2e_status_t old_status = e2e_dataset_open("/nonexistent/set", nullptr, &ds);
  const std::string old_error = e2e_last_error();
  EXPECT_NE(old_status, E2E_OK);
  EXPECT_EQ(e2e_dataset_create("/nonexistent/set", nullptr, &ds), old_status);
  EXPECT_EQ(ds, nullptr);
  EXPECT_NE(old_error.find("/nonexistent/set"), std::string::npos) << old_error;
}

}  // namespace

#pragma GCC diagnostic pop
