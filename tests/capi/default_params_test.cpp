// e2e_<x>_default_params writes only the caller's struct: a program built against older headers
// (a shorter struct) is not overrun; a newer one than the library knows is refused.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "e2e/e2e.h"

namespace {

template <typename Params>
using Sized = e2e_status_t (*)(Params*, size_t);
template <typename Params>
using Plain = e2e_status_t (*)(Params*);

template <typename Params>
void check_default_params(Sized<Params> sized, Plain<Params> plain, const char* name) {
  SCOPED_TRACE(name);
  // The library's own size, from the plain symbol and from the sized one.
  Params full{}, via_macro{};
  ASSERT_EQ(plain(&full), E2E_OK);
  EXPECT_EQ(full.struct_size, sizeof(Params));
  ASSERT_EQ(sized(&via_macro, sizeof via_macro), E2E_OK);
  EXPECT_EQ(via_macro.struct_size, sizeof(Params));

  // An older caller's struct: 8 bytes, then bytes that belong to someone else.
  constexpr std::size_t kOld = 8;
  std::vector<std::uint8_t> buffer(sizeof(Params) + 64, 0xAB);
  auto* older = reinterpret_cast<Params*>(buffer.data());
  ASSERT_EQ(sized(older, kOld), E2E_OK);
  std::uint32_t size = 0;
  std::memcpy(&size, buffer.data(), sizeof size);
  EXPECT_EQ(size, kOld);
  for (std::size_t i = kOld; i < buffer.size(); ++i) ASSERT_EQ(buffer[i], 0xAB) << "byte " << i;

  EXPECT_EQ(sized(older, sizeof(Params) + 8), E2E_ERR_ABI_MISMATCH);
  EXPECT_NE(std::string(e2e_last_error()).find("larger than this library"), std::string::npos);
  EXPECT_EQ(sized(older, 2), E2E_ERR_INVALID_ARG);
  EXPECT_EQ(sized(nullptr, sizeof(Params)), E2E_ERR_INVALID_ARG);
  EXPECT_EQ(plain(nullptr), E2E_ERR_INVALID_ARG);
}

#define CHECK_DEFAULTS(fn, Params) check_default_params<Params>(fn##_sized, (fn), #fn)

TEST(DefaultParams, EveryStructIsFilledToTheCallersSizeOnly) {
  CHECK_DEFAULTS(e2e_world_default_params, e2e_world_params_t);
  CHECK_DEFAULTS(e2e_step_many_default_params, e2e_step_many_params_t);
  CHECK_DEFAULTS(e2e_map_draw_default_params, e2e_map_draw_params_t);
  CHECK_DEFAULTS(e2e_map_load_default_params, e2e_map_load_params_t);
  CHECK_DEFAULTS(e2e_route_follower_default_params, e2e_route_follower_params_t);
  CHECK_DEFAULTS(e2e_model_default_params, e2e_model_params_t);
  CHECK_DEFAULTS(e2e_train_default_params, e2e_train_params_t);
  CHECK_DEFAULTS(e2e_test_loss_default_params, e2e_test_loss_params_t);
  CHECK_DEFAULTS(e2e_collect_default_params, e2e_collect_params_t);
  CHECK_DEFAULTS(e2e_data_read_default_params, e2e_data_read_params_t);
  CHECK_DEFAULTS(e2e_prepare_default_params, e2e_prepare_params_t);
  CHECK_DEFAULTS(e2e_dataset_default_params, e2e_dataset_params_t);
  CHECK_DEFAULTS(e2e_eval_default_params, e2e_eval_params_t);
}

// An older caller's shorter struct is read with the library's defaults for the rest: a world
// reset with just the first fields of e2e_world_params_t set.
TEST(DefaultParams, AShorterStructIsReadWithDefaultsForTheRest) {
  std::vector<std::uint8_t> buffer(sizeof(e2e_world_params_t), 0xCD);
  auto* p = reinterpret_cast<e2e_world_params_t*>(buffer.data());
  const std::size_t old_size = offsetof(e2e_world_params_t, town) + sizeof(p->town);
  ASSERT_EQ(e2e_world_default_params_sized(p, old_size), E2E_OK);
  p->town = "town2";
  e2e_world_t* w = nullptr;
  ASSERT_EQ(e2e_world_create(&w), E2E_OK);
  EXPECT_EQ(e2e_world_reset(w, p), E2E_OK) << e2e_last_error();
  EXPECT_EQ(e2e_world_destroy(w), E2E_OK);
}

}  // namespace
