#pragma once
// A top-down picture of a World, north up: the town and the episode's route drawn once as the
// background (map::draw_map, the same look as `e2e map draw`), then per frame every vehicle as an
// oriented box (the ego blue, with a white nose mark; brake lights red) and every traffic light as
// a dot of its colour on each stop line it governs. Drawing a frame copies the background and draws
// a few dozen polygons, so a video costs little next to the simulation.
#include <vector>

#include <opencv2/core.hpp>

#include "core/map/road_network.hpp"
#include "core/map/route.hpp"
#include "core/world/world.hpp"
#include "core/world/world_snapshot.hpp"

namespace e2e::eval {

class TopdownView {
 public:
  // The background of the world's town and current route. Error(kInvalidArg) for pixels_per_m
  // outside (0, 20] or a picture too large.
  TopdownView(const world::World& world, double pixels_per_m);

  // Whether this view's background shows the world's town and route at this scale.
  bool shows(const world::World& world, double pixels_per_m) const;
  // The world now, into `frame` (BGR, the background's size; reallocated only if it differs).
  void draw(const world::World& world, cv::Mat& frame);
  cv::Size size() const { return background_.size(); }

 private:
  cv::Point to_pixel(double x, double y) const;  // in 1/8 pixel (OpenCV's shifted coordinates)

  double ppm_;
  int margin_;
  map::Bounds bounds_;
  const void* network_;  // identity of the town's data
  std::vector<map::RouteSegment> route_;
  cv::Mat background_;
  world::WorldSnapshot snapshot_;
};

}  // namespace e2e::eval
