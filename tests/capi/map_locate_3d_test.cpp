// e2e_map_locate_3d: the height of the query point picks the level where roads cross (the
// bridge of tests/data/map/bridge.xodr over road "ground"), a non-finite z is refused by name,
// and an older caller's e2e_location_t (without z) is written only up to its own size.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <string>

#include "e2e/e2e.h"

namespace {

constexpr double kSouthEast = -0.7853981633974483;

std::string road_of(const e2e_map_t* map, const e2e_location_t& loc) {
  char buf[64];
  size_t needed = 0;
  EXPECT_EQ(e2e_map_road_id(map, loc.road_index, buf, sizeof buf, &needed), E2E_OK);
  return buf;
}

TEST(MapLocate3d, TheHeightPicksTheBridgeOrTheRoadBelow) {
  e2e_map_t* map = nullptr;
  const std::string path = std::string(E2E_TEST_DATA_DIR) + "/map/bridge.xodr";
  ASSERT_EQ(e2e_map_load(path.c_str(), &map), E2E_OK) << e2e_last_error();
  e2e_location_t loc;
  std::memset(&loc, 0, sizeof loc);
  loc.struct_size = sizeof loc;
  ASSERT_EQ(e2e_map_locate_3d(map, 0.5, -1.0, 0.0, kSouthEast, &loc), E2E_OK) << e2e_last_error();
  EXPECT_TRUE(loc.found);
  EXPECT_EQ(road_of(map, loc), "ground");
  EXPECT_NEAR(loc.z, 0.0, 1e-9);
  ASSERT_EQ(e2e_map_locate_3d(map, 0.5, -1.0, 6.6, kSouthEast, &loc), E2E_OK);
  EXPECT_EQ(road_of(map, loc), "bridge");
  EXPECT_NEAR(loc.z, 6.5, 1e-6);
  // No heading known (NaN yaw): the level still decides.
  ASSERT_EQ(e2e_map_locate_3d(map, 0.5, -1.0, 0.0, std::nan(""), &loc), E2E_OK);
  EXPECT_EQ(road_of(map, loc), "ground");
  // The planar call keeps answering by heading, and fills z too.
  ASSERT_EQ(e2e_map_locate(map, 0.5, -1.0, kSouthEast, &loc), E2E_OK);
  EXPECT_EQ(road_of(map, loc), "bridge");
  EXPECT_NEAR(loc.z, 6.5, 1e-6);

  EXPECT_EQ(e2e_map_locate_3d(map, 0.5, -1.0, std::numeric_limits<double>::infinity(), 0, &loc),
            E2E_ERR_INVALID_ARG);
  EXPECT_NE(std::string(e2e_last_error()).find("z is not finite"), std::string::npos)
      << e2e_last_error();

  // A caller built before z was appended: nothing is written past its struct.
  struct {
    e2e_location_t loc;
    double after;
  } old;
  std::memset(&old, 0, sizeof old);
  old.loc.struct_size = offsetof(e2e_location_t, z);
  old.loc.z = -123;
  ASSERT_EQ(e2e_map_locate_3d(map, 0.5, -1.0, 6.6, kSouthEast, &old.loc), E2E_OK);
  EXPECT_TRUE(old.loc.found);
  EXPECT_EQ(old.loc.z, -123);
  EXPECT_EQ(e2e_map_destroy(map), E2E_OK);
}

}  // namespace
