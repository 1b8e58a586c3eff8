#pragma once
// A top-down picture of a town: ground, road surface, junctions, sidewalks and curbs, lane marks
// by type and colour, stop lines, traffic lights, speed signs with their limit, optionally a route
// with the command at each of its junctions, a scale bar in metres and the town's name.
#include <string>

#include <opencv2/core.hpp>

#include "core/map/road_network.hpp"
#include "core/map/route.hpp"

namespace e2e::map {

struct DrawOptions {
  double pixels_per_m = 4.0;
  bool show_lights = true;
  bool show_signs = true;
  int margin_px = 40;
};

// A BGR image, north up. Error(kInvalidArg) for bad options or a picture too large.
cv::Mat draw_map(const RoadNetwork& network, const Route* route, const DrawOptions& options);

// draw_map written as PNG, atomically; Error(kIo) naming the path if it cannot be written.
void write_map_png(const RoadNetwork& network, const Route* route, const DrawOptions& options,
                   const std::string& path);

}  // namespace e2e::map
