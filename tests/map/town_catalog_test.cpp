// Town names: the built-ins, generated seeds, files, and what is wrong with a bad name.
#include <gtest/gtest.h>

#include <string>

#include "core/base/error.hpp"
#include "core/map/town_catalog.hpp"
#include "tests/map/towns_test_support.hpp"

namespace e2e::map {
namespace {

// The error a town name gives, as "<code>: <message>"-checkable parts.
Error error_of(const std::string& name) {
  try {
    open_town(name);
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "'" << name << "' opened without an error";
  return Error(ErrorCode::kInternal, "");
}

bool mentions(const Error& e, const std::string& text) {
  return std::string(e.what()).find(text) != std::string::npos;
}

TEST(TownCatalog, OpensBuiltInAndGeneratedTowns) {
  EXPECT_GE(open_town("town1").stats().junctions, 12);
  EXPECT_GE(open_town("town2").stats().junctions, 8);
  EXPECT_GT(open_town("gen:42").stats().junctions, 0);
  EXPECT_EQ(open_town("gen:18446744073709551615").source_name(), "gen:18446744073709551615");
}

TEST(TownCatalog, OpensOpenDriveFiles) {
  E2E_REQUIRE_TOWN("Town02");
  const RoadNetwork net = open_town(test::town_path("Town02"));
  EXPECT_EQ(net.stats().junctions, 8);
  EXPECT_EQ(net.source_name(), "Town02.xodr");
}

TEST(TownCatalog, MalformedSeedIsInvalidArgumentNamingIt) {
  for (const std::string name :
       {"gen:abc", "gen:", "gen:-1", "gen:12x", "gen:1.5", "gen:99999999999999999999"}) {
    const Error e = error_of(name);
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArg) << name;
    EXPECT_TRUE(mentions(e, "'" + name + "'")) << e.what();
    EXPECT_TRUE(mentions(e, "unsigned")) << e.what();
  }
}

TEST(TownCatalog, MissingFileIsIoErrorNamingIt) {
  for (const std::string name : {"/nowhere/Town09.xodr", "no_such_town.xodr"}) {
    const Error e = error_of(name);
    EXPECT_EQ(e.code(), ErrorCode::kIo) << name;
    EXPECT_TRUE(mentions(e, name)) << e.what();
  }
}

TEST(TownCatalog, UnknownNameIsInvalidArgumentListingValidNames) {
  for (const std::string name : {"town3", "Town1", ""}) {
    const Error e = error_of(name);
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArg) << name;
    EXPECT_TRUE(mentions(e, "'" + name + "'")) << e.what();
    EXPECT_TRUE(mentions(e, "town1, town2, gen:<seed>")) << e.what();
    EXPECT_TRUE(mentions(e, ".xodr")) << e.what();
  }
}

TEST(TownCatalog, TownDocumentIsWhatTheNetworkIsBuiltFrom) {
  const odr::Document doc = town_document("town2");
  EXPECT_EQ(doc.roads.size(), open_town("town2").document().roads.size());
  EXPECT_EQ(doc.header.name, "town2");
}

}  // namespace
}  // namespace e2e::map
