// The map part of the C ABI takes parameter structs as every other part does: only the caller's
// struct_size bytes are read, the rest are the defaults (an older caller's shorter struct).
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "e2e/e2e.h"

namespace {

struct Padded {
  e2e_route_follower_params_t params;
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
  ASSERT_EQ(e2e_route_follower_default_params(&p.params), E2E_OK);
  p.params.struct_size = offsetof(e2e_route_follower_params_t, max_deviation_m);
  p.params.max_deviation_m = std::numeric_limits<double>::quiet_NaN();
  e2e_route_follower_t* follower = nullptr;
  EXPECT_EQ(e2e_route_follower_create(route, &p.params, &follower), E2E_OK) << e2e_last_error();
  EXPECT_EQ(e2e_route_follower_destroy(follower), E2E_OK);
  // The whole struct with the NaN is an error naming the field.
  p.params.struct_size = sizeof(e2e_route_follower_params_t);
  EXPECT_EQ(e2e_route_follower_create(route, &p.params, &follower), E2E_ERR_INVALID_ARG);
  EXPECT_NE(std::string(e2e_last_error()).find("max_deviation_m"), std::string::npos);
  EXPECT_EQ(e2e_route_destroy(route), E2E_OK);
  EXPECT_EQ(e2e_map_destroy(map), E2E_OK);
}

TEST(MapParams, AnOlderDrawStructReadsOnlyItsOwnFields) {
  e2e_map_t* map = nullptr;
  ASSERT_EQ(e2e_map_load("town2", &map), E2E_OK) << e2e_last_error();
  e2e_map_draw_params_t d;
  ASSERT_EQ(e2e_map_draw_default_params(&d), E2E_OK);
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

namespace {

TEST(MapParams, LocateManyStepsThroughTheCallersArrayAtItsOwnSize) {
  e2e_map_t* map = nullptr;
  ASSERT_EQ(e2e_map_load("town2", &map), E2E_OK) << e2e_last_error();
  e2e_route_t* route = nullptr;
  ASSERT_EQ(e2e_route_default(map, &route), E2E_OK);
  double x = 0, y = 0, yaw = 0;
  ASSERT_EQ(e2e_route_start(route, &x, &y, &yaw), E2E_OK);
  const double poses[9] = {x, y, yaw, x, y, yaw, x, y, yaw};
  // An older caller's elements end before speed_limit_kmh.
  const size_t old_size = offsetof(e2e_location_t, speed_limit_kmh);
  std::vector<unsigned char> buf(3 * old_size + 16, 0xAB);
  for (int i = 0; i < 3; ++i) {
    const uint32_t size = static_cast<uint32_t>(old_size);
    std::memcpy(buf.data() + i * old_size, &size, sizeof(size));
  }
  ASSERT_EQ(e2e_map_locate_many(map, poses, 3, reinterpret_cast<e2e_location_t*>(buf.data())),
            E2E_OK)
      << e2e_last_error();
  for (int i = 0; i < 3; ++i) {
    e2e_location_t loc{};
    std::memcpy(&loc, buf.data() + i * old_size, old_size);
    EXPECT_EQ(loc.struct_size, old_size) << i;
    EXPECT_EQ(loc.found, 1) << i;
    EXPECT_GE(loc.lane_index, 0) << i;
  }
  for (size_t k = 3 * old_size; k < buf.size(); ++k) EXPECT_EQ(buf[k], 0xAB) << k;
  // Elements of different sizes are an error naming the first that differs.
  const uint32_t other = sizeof(e2e_location_t);
  std::memcpy(buf.data() + 2 * old_size, &other, sizeof(other));
  EXPECT_EQ(e2e_map_locate_many(map, poses, 3, reinterpret_cast<e2e_location_t*>(buf.data())),
            E2E_ERR_INVALID_ARG);
  EXPECT_NE(std::string(e2e_last_error()).find("out[2].struct_size"), std::string::npos)
      << e2e_last_error();
  EXPECT_EQ(e2e_route_destroy(route), E2E_OK);
  EXPECT_EQ(e2e_map_destroy(map), E2E_OK);
}

}  // namespace
