#pragma once
// Town names as users give them: "town1" (training), "town2" (testing), "gen:<seed>" (a town
// generated from an unsigned 64-bit seed) or a path to an OpenDRIVE (.xodr) file.
#include <string>
#include <vector>

#include "core/map/odr_model.hpp"
#include "core/map/opendrive_loader.hpp"
#include "core/map/road_network.hpp"

namespace e2e::map {

// The OpenDRIVE description of a town (generated, or read from the file with `options`, adding
// what the loader repaired to `warnings` when given).
// Errors: kInvalidArg for an unknown name (listing the valid ones) or a malformed seed (naming
// it); kIo for a missing or unreadable file (naming it); kFormat for a malformed file.
odr::Document town_document(const std::string& name, const LoadOptions& options = {},
                            std::vector<std::string>* warnings = nullptr);

// The road network of a town, with the same errors and the loader's warnings. Its source name is
// the town name, or the file's base name for a file.
RoadNetwork open_town(const std::string& name, const LoadOptions& options = {});

}  // namespace e2e::map
