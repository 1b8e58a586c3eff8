// The map part of the C ABI takes parameter structs as every other part does: only the caller's
// struct_size bytes are read, the rest are the defaults (an older caller's shorter struct).
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>

#include "e2e/e2e.h"

namespace {

struct Padded {
  e2e_follower_params_t params;
  double beyond[4];
};

TEST(MapParams, AnOlderFollowerStructReadsOnlyItsOwnFields) {
  e2e_map_t* map = nullptr;
  ASSERT_EQ(e2e_map_load("town2", &map), E2E_OK) << e2e_last_error();
  e2e_route_t* route = nullptr;
  ASSERT_EQ(e2e_route_default(map, &route), E2E_OK) << e2e_last_error();
  // A caller whose struct ends before max_deviation_m, with NaN where that field would be.
  Padded p;
  std::memset(&p, 0, sizeof(p));
  ASSERT_EQ(e2e_follower_default_params(&p.params), E2E_OK);
  p.params.struct_size = offsetof(e2e_follower_params_t, max_deviation_m);
  p.params.max_deviation_m = std::numeric_limits<double>::quiet_NaN();
  e2e_route_follower_t* follower = nullptr;
  EXPECT_EQ(e2e_route_follower_create(route, &p.params, &follower), E2E_OK) << e2e_last_error();
  EXPECT_EQ(e2e_route_follower_destroy(follower), E2E_OK);
  // The whole struct with the NaN is an error naming the field.
  p.params.struct_size = sizeof(e2e_follower_params_t);
  EXPECT_EQ(e2e_route_follower_create(route, &p.params, &follower), E2E_ERR_INVALID_ARG);
  EXPECT_NE(std::string(e2e_last_error()).find("max_deviation_m"), std::string::npos);
  EXPECT_EQ(e2e_route_destroy(route), E2E_OK);
  EXPECT_EQ(e2e_map_destroy(map), E2E_OK);
}

TEST(MapParams, AnOlderDrawStructReadsOnlyItsOwnFields) {
  e2e_map_t* map = nullptr;
  ASSERT_EQ(e2e_map_load("town2", &map), E2E_OK) << e2e_last_error();
  e2e_draw_params_t d;
  ASSERT_EQ(e2e_draw_default_params(&d), E2E_OK);
  // Only struct_size is the caller's: pixels_per_m (NaN here) must come from the defaults.
  d.struct_size = sizeof(uint32_t);
  d.pixels_per_m = std::numeric_limits<double>::quiet_NaN();
  const std::string png =
      (std::filesystem::temp_directory_path() / "e2e_map_params_test.png").string();
  EXPECT_EQ(e2e_map_draw_png(map, nullptr, &d, png.c_str()), E2E_OK) << e2e_last_error();
  EXPECT_TRUE(std::filesystem::exists(png));
  std::filesystem::remove(png);
  d.struct_size = sizeof(d);
  EXPECT_EQ(e2e_map_draw_png(map, nullptr, &d, png.c_str()), E2E_ERR_INVALID_ARG);
  EXPECT_EQ(e2e_map_destroy(map), E2E_OK);
}

}  // namespace
