#pragma once
// A uniform grid over the segments of many polylines (lane marks, curb lines), answering "which
// polylines does this footprint touch" in a few cell lookups. Built once per network.
#include <cstdint>
#include <vector>

#include "core/map/road_network.hpp"

namespace e2e::world {

class PolylineIndex {
 public:
  PolylineIndex() = default;
  // `z`, when given, holds each point's height (a road with relief); then touching() with a
  // height skips segments more than map::kSameLevelM above or below it.
  void add(const std::vector<map::Point2>& points, int id, const std::vector<double>* z = nullptr);
  // Call once after the last add().
  void build(double cell_m = 8.0);

  // Appends (without repeats) to `out` the ids of polylines that cross or lie inside the convex
  // quadrilateral `quad` (counter-clockwise or clockwise corners). `out` is cleared first.
  void touching(const double (&quad)[4][2], std::vector<int>& out, const double* z = nullptr) const;

 private:
  struct Segment {
    double ax, ay, bx, by;
    int id;
    double z;  // mean height of the segment
  };
  std::vector<Segment> segments_;
  std::vector<std::uint32_t> cell_start_, cell_items_;
  double x0_ = 0, y0_ = 0, cell_ = 8;
  int nx_ = 0, ny_ = 0;
};

}  // namespace e2e::world
