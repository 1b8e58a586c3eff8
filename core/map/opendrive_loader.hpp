#pragma once
// OpenDRIVE (1.4-1.6 subset that drives a town: plan view, lanes, marks, links, junctions,
// signals, objects, controllers) read into the plain model of odr_model.hpp.
//
// Every problem in the input is Error(kFormat) with a message "<source>:<line>: <what>", naming
// the element and attribute, e.g.
//   Town01.xodr:1234: <geometry> attribute 'length' is not a number: "abc"
// except the faults that real maps carry and other loaders read past (opendrive_repairs.hpp):
// those are repaired, each with a warning in the same form followed by what was done, unless the
// load is strict. The parser never aborts and never loops on hostile input: it is fuzzed
// (tests/fuzz).
#include <string>
#include <string_view>
#include <vector>

#include "core/map/odr_model.hpp"
#include "core/map/opendrive_repairs.hpp"

namespace e2e::map {

// Bounds on what a document may describe, so that hostile input cannot make the network's
// sampling take unbounded time or memory. Real towns are far inside them.
inline constexpr double kMaxRoadLengthM = 1e5;
inline constexpr double kMaxCoordinateM = 1e7;
inline constexpr double kMaxCurvature = 10;           // 1/m, for arcs and spirals
inline constexpr double kMaxTotalLaneLengthM = 5e5;   // sum over lanes of their section's length
inline constexpr double kMaxTotalRoadLengthM = 2e5;   // sum of the roads' lengths
inline constexpr double kMaxElevationM = 1e4;         // an <elevation>'s height at its start
inline constexpr double kMaxSuperelevationRad = 1.5;  // a <superelevation>'s roll at its start

struct LoadOptions {
  // Refuse the tolerated faults (Error(kFormat), as for any other fault) instead of repairing them.
  bool strict = false;
};

// Parses a whole .xodr text; `source_name` prefixes every error and warning (a file name,
// usually). Also runs check_document(), so what comes back is consistent enough to build a
// RoadNetwork. The warnings of what was repaired, one line each, are appended to `warnings` (when
// given; the repairs happen either way).
odr::Document parse_opendrive(std::string_view xml, const std::string& source_name,
                              const LoadOptions& options = {},
                              std::vector<std::string>* warnings = nullptr);

// Reads and parses a file; an unreadable file is Error(kIo). Messages name the file's base name.
odr::Document load_opendrive_file(const std::string& path, const LoadOptions& options = {},
                                  std::vector<std::string>* warnings = nullptr);

// Checks what XML syntax cannot: references (road links, lane links, junction connections and
// lane links, signal references, controller controls) name things that exist, ids are unique, and
// geometry is possible (positive finite lengths, increasing s, plan view records and lane sections
// inside the road, the size limits above). Error(kFormat) names the element's line when the
// document came from a file (source_line > 0). With `tolerated`, the faults that
// repair_document mends go there instead of being errors. RoadNetwork calls it too (without), so
// documents built in code (the town generator) get the same guarantees.
void check_document(const odr::Document& doc, const std::string& source_name,
                    std::vector<ToleratedFault>* tolerated = nullptr);

}  // namespace e2e::map
