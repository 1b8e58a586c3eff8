#include <gtest/gtest.h>

#include <string>
#include <thread>

#include "capi/src/api_guard.hpp"
#include "e2e/e2e.h"

TEST(BaseApi, VersionMatchesHeader) {
  EXPECT_EQ(e2e_abi_version(), static_cast<uint32_t>(E2E_ABI_VERSION));
  const std::string expected = std::to_string(E2E_VERSION_MAJOR) + "." +
                               std::to_string(E2E_VERSION_MINOR) + "." +
                               std::to_string(E2E_VERSION_PATCH);
  EXPECT_EQ(expected, e2e_version_string());
}

TEST(BaseApi, EveryStatusHasAName) {
  for (int s = 0; s >= -9; --s) {
    const std::string name = e2e_status_string(static_cast<e2e_status_t>(s));
    EXPECT_NE(name, "E2E_ERR_UNKNOWN") << s;
    EXPECT_EQ(name.rfind("E2E_", 0), 0u);
  }
  EXPECT_STREQ(e2e_status_string(static_cast<e2e_status_t>(-99)), "E2E_ERR_UNKNOWN");
}
