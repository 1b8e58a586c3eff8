#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/base/error.hpp"
#include "core/world/vehicle_control.hpp"
#include "core/world/weather.hpp"

namespace e2e::world {
namespace {

TEST(VehicleControl, ClampsOutOfRangeValues) {
  const VehicleControl c = sanitize_control({-3, 1.5, -0.2, true, false});
  EXPECT_EQ(c.steer, -1.0);
  EXPECT_EQ(c.throttle, 1.0);
  EXPECT_EQ(c.brake, 0.0);
  EXPECT_TRUE(c.reverse);
}

TEST(VehicleControl, RejectsNonFiniteNamingTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    VehicleControl c;
    const char* field;
  } cases[] = {{{nan, 0, 0, false, false}, "control.steer"},
               {{0, nan, 0, false, false}, "control.throttle"},
               {{0, 0, inf, false, false}, "control.brake"}};
  for (const Case& k : cases) {
    try {
      sanitize_control(k.c);
      FAIL() << "no error for " << k.field;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kInvalidArg);
      EXPECT_NE(std::string(e.what()).find(k.field), std::string::npos) << e.what();
    }
  }
}

TEST(Weather, KnownNamesAndIds) {
  EXPECT_EQ(weather_by_name("ClearNoon").id, 1);
  EXPECT_EQ(weather_by_name("CloudySunset").id, 9);
  EXPECT_EQ(weather_by_id(8).name, "ClearSunset");
  try {
    weather_by_name("Sunny");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArg);
    EXPECT_NE(std::string(e.what()).find("ClearNoon"), std::string::npos) << e.what();
  }
  EXPECT_THROW(weather_by_id(99), Error);
}

}  // namespace
}  // namespace e2e::world
