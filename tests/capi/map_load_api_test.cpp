// Loading maps over the C ABI: the faults the loader repairs come back as warnings through
// e2e_map_get_info (their count) and e2e_map_warning (each, with the size-query convention of
// e2e_base.h), and e2e_map_load_params_t.strict refuses them, read at the caller's struct_size.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "e2e/e2e.h"

namespace {

std::string data_path(const char* file) {
  return std::string(E2E_TEST_DATA_DIR) + "/map/" + file;
}

std::string text_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string warning(const e2e_map_t* map, uint32_t index) {
  size_t needed = 0;
  EXPECT_EQ(e2e_map_warning(map, index, nullptr, 0, &needed), E2E_OK) << e2e_last_error();
  std::string text(needed, '\0');
  EXPECT_EQ(e2e_map_warning(map, index, text.data(), text.size(), &needed), E2E_OK);
  text.resize(needed > 0 ? needed - 1 : 0);
  return text;
}

TEST(MapLoadApi, RepairedFaultsAreWarningsOfTheMap) {
  e2e_map_t* map = nullptr;
  ASSERT_EQ(e2e_map_load(data_path("dangling_lane_links.xodr").c_str(), &map), E2E_OK)
      << e2e_last_error();
  e2e_map_info_t info{};
  info.struct_size = sizeof(info);
  ASSERT_EQ(e2e_map_get_info(map, &info), E2E_OK);
  ASSERT_EQ(info.warnings, 3u);
  for (uint32_t k = 0; k < info.warnings; ++k) {
    const std::string w = warning(map, k);
    EXPECT_EQ(w.rfind("dangling_lane_links.xodr:", 0), 0u) << w;
    EXPECT_NE(w.find("; the link is dropped"), std::string::npos) << w;
    EXPECT_EQ(w.find('\n'), std::string::npos) << w;
  }
  EXPECT_NE(warning(map, 0).find("<lane> -2 of road \"b\""), std::string::npos);

  // A short buffer is BUFFER_TOO_SMALL with the size needed, and nothing is written to it.
  size_t needed = 0;
  ASSERT_EQ(e2e_map_warning(map, 0, nullptr, 0, &needed), E2E_OK);
  std::vector<char> shorter(needed - 1, 'x');
  EXPECT_EQ(e2e_map_warning(map, 0, shorter.data(), shorter.size(), &needed),
            E2E_ERR_BUFFER_TOO_SMALL);
  EXPECT_EQ(needed, shorter.size() + 1);
  for (char c : shorter) ASSERT_EQ(c, 'x');
  EXPECT_EQ(e2e_map_warning(map, 3, nullptr, 0, &needed), E2E_ERR_INVALID_ARG);
  EXPECT_NE(std::string(e2e_last_error()).find("index 3"), std::string::npos);
  EXPECT_EQ(e2e_map_warning(nullptr, 0, nullptr, 0, &needed), E2E_ERR_INVALID_ARG);

  // An older caller's info struct, ending before `warnings`, gets only its own bytes.
  struct {
    e2e_map_info_t info;
    unsigned char beyond[8];
  } older;
  std::memset(&older, 0xAB, sizeof(older));
  older.info.struct_size = offsetof(e2e_map_info_t, warnings);
  ASSERT_EQ(e2e_map_get_info(map, &older.info), E2E_OK);
  EXPECT_EQ(older.info.roads, info.roads);
  const auto* bytes = reinterpret_cast<const unsigned char*>(&older);
  for (size_t k = offsetof(e2e_map_info_t, warnings); k < sizeof(older); ++k)
    ASSERT_EQ(bytes[k], 0xAB) << k;
  EXPECT_EQ(e2e_map_destroy(map), E2E_OK);
}

TEST(MapLoadApi, ABuiltInTownHasNoWarnings) {
  e2e_map_t* map = nullptr;
  ASSERT_EQ(e2e_map_load("town2", &map), E2E_OK) << e2e_last_error();
  e2e_map_info_t info{};
  info.struct_size = sizeof(info);
  ASSERT_EQ(e2e_map_get_info(map, &info), E2E_OK);
  EXPECT_EQ(info.warnings, 0u);
  size_t needed = 0;
  EXPECT_EQ(e2e_map_warning(map, 0, nullptr, 0, &needed), E2E_ERR_INVALID_ARG);
  EXPECT_EQ(e2e_map_destroy(map), E2E_OK);
}

TEST(MapLoadApi, StrictRefusesWhatIsOtherwiseRepaired) {
  e2e_map_load_params_t p;
  ASSERT_EQ(e2e_map_load_default_params(&p), E2E_OK);
  EXPECT_EQ(p.strict, 0);
  p.strict = 1;
  const std::string path = data_path("repeated_signal_ids.xodr");
  e2e_map_t* map = nullptr;
  EXPECT_EQ(e2e_map_load_with_params(path.c_str(), &p, &map), E2E_ERR_FORMAT);
  EXPECT_EQ(map, nullptr);
  const std::string error = e2e_last_error();
  EXPECT_NE(error.find("repeated_signal_ids.xodr:45: <signal> of road \"a\""), std::string::npos)
      << error;
  EXPECT_NE(error.find("\"L1\""), std::string::npos) << error;

  const std::string xml = text_of(data_path("repeated_object_ids.xodr"));
  EXPECT_EQ(e2e_map_load_xodr_string_with_params(xml.data(), xml.size(), "objects.xodr", &p, &map),
            E2E_ERR_FORMAT);
  EXPECT_NE(std::string(e2e_last_error()).find("objects.xodr:"), std::string::npos);
  EXPECT_NE(std::string(e2e_last_error()).find("\"o20\""), std::string::npos);

  // Without params, or with an older caller's struct that ends before `strict` (whatever lies
  // beyond it), the defaults apply: repaired, with a warning.
  for (const e2e_map_load_params_t* params : {static_cast<e2e_map_load_params_t*>(nullptr), &p}) {
    p.struct_size = sizeof(uint32_t);
    ASSERT_EQ(e2e_map_load_xodr_string_with_params(xml.data(), xml.size(), nullptr, params, &map),
              E2E_OK)
        << e2e_last_error();
    e2e_map_info_t info{};
    info.struct_size = sizeof(info);
    ASSERT_EQ(e2e_map_get_info(map, &info), E2E_OK);
    EXPECT_EQ(info.warnings, 1u);
    EXPECT_EQ(warning(map, 0).rfind("<string>:", 0), 0u);
    EXPECT_EQ(e2e_map_destroy(map), E2E_OK);
  }
  p.struct_size = sizeof(p) + 4;
  EXPECT_EQ(e2e_map_load_with_params(path.c_str(), &p, &map), E2E_ERR_ABI_MISMATCH);
  EXPECT_EQ(e2e_map_load_with_params(nullptr, nullptr, &map), E2E_ERR_INVALID_ARG);
}

}  // namespace
