#include "core/world/polyline_index.hpp"

#include <algorithm>
#include <cmath>

namespace e2e::world {

namespace {

double cross(double ax, double ay, double bx, double by, double cx, double cy) {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

bool segments_cross(double ax, double ay, double bx, double by, double cx, double cy, double dx,
                    double dy) {
  const double d1 = cross(cx, cy, dx, dy, ax, ay), d2 = cross(cx, cy, dx, dy, bx, by);
  const double d3 = cross(ax, ay, bx, by, cx, cy), d4 = cross(ax, ay, bx, by, dx, dy);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

bool inside_quad(const double (&q)[4][2], double x, double y) {
  int sign = 0;
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    const double c = cross(q[i][0], q[i][1], q[j][0], q[j][1], x, y);
    const int s = c > 0 ? 1 : (c < 0 ? -1 : 0);
    if (s == 0) continue;
    if (sign == 0) sign = s;
    if (s != sign) return false;
  }
  return true;
}

}  // namespace

void PolylineIndex::add(const std::vector<map::Point2>& points, int id,
                        const std::vector<double>* z) {
  const bool heights = z != nullptr && z->size() == points.size();
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const double mid = heights ? 0.5 * ((*z)[i] + (*z)[i + 1]) : 0.0;
    segments_.push_back({points[i].x, points[i].y, points[i + 1].x, points[i + 1].y, id, mid});
  }
}

void PolylineIndex::build(double cell_m) {
  cell_ = cell_m;
  if (segments_.empty()) return;
  double x1 = -1e300, y1 = -1e300;
  x0_ = y0_ = 1e300;
  for (const Segment& s : segments_) {
    x0_ = std::min({x0_, s.ax, s.bx});
    y0_ = std::min({y0_, s.ay, s.by});
    x1 = std::max({x1, s.ax, s.bx});
    y1 = std::max({y1, s.ay, s.by});
  }
  nx_ = static_cast<int>((x1 - x0_) / cell_) + 1;
  ny_ = static_cast<int>((y1 - y0_) / cell_) + 1;
  std::vector<std::vector<std::uint32_t>> cells(static_cast<std::size_t>(nx_) * ny_);
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const Segment& s = segments_[i];
    const int cx0 = static_cast<int>((std::min(s.ax, s.bx) - x0_) / cell_);
    const int cx1 = static_cast<int>((std::max(s.ax, s.bx) - x0_) / cell_);
    const int cy0 = static_cast<int>((std::min(s.ay, s.by) - y0_) / cell_);
    const int cy1 = static_cast<int>((std::max(s.ay, s.by) - y0_) / cell_);
    for (int cy = cy0; cy <= cy1; ++cy) {
      for (int cx = cx0; cx <= cx1; ++cx) {
        cells[static_cast<std::size_t>(cy) * nx_ + cx].push_back(static_cast<std::uint32_t>(i));
      }
    }
  }
  cell_start_.assign(cells.size() + 1, 0);
  for (std::size_t c = 0; c < cells.size(); ++c) {
    cell_start_[c + 1] = cell_start_[c] + static_cast<std::uint32_t>(cells[c].size());
    cell_items_.insert(cell_items_.end(), cells[c].begin(), cells[c].end());
  }
}

void PolylineIndex::touching(const double (&quad)[4][2], std::vector<int>& out,
                             const double* z) const {
  out.clear();
  if (nx_ == 0) return;
  double qx0 = 1e300, qy0 = 1e300, qx1 = -1e300, qy1 = -1e300;
  for (const auto& p : quad) {
    qx0 = std::min(qx0, p[0]);
    qy0 = std::min(qy0, p[1]);
    qx1 = std::max(qx1, p[0]);
    qy1 = std::max(qy1, p[1]);
  }
  const int cx0 = std::max(0, static_cast<int>(std::floor((qx0 - x0_) / cell_)));
  const int cy0 = std::max(0, static_cast<int>(std::floor((qy0 - y0_) / cell_)));
  const int cx1 = std::min(nx_ - 1, static_cast<int>(std::floor((qx1 - x0_) / cell_)));
  const int cy1 = std::min(ny_ - 1, static_cast<int>(std::floor((qy1 - y0_) / cell_)));
  for (int cy = cy0; cy <= cy1; ++cy) {
    for (int cx = cx0; cx <= cx1; ++cx) {
      const std::size_t c = static_cast<std::size_t>(cy) * nx_ + cx;
      for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
        const Segment& s = segments_[cell_items_[k]];
        if (std::find(out.begin(), out.end(), s.id) != out.end()) continue;
        if (z != nullptr && std::abs(*z - s.z) > map::kSameLevelM) continue;
        bool hit = inside_quad(quad, s.ax, s.ay) || inside_quad(quad, s.bx, s.by);
        for (int e = 0; e < 4 && !hit; ++e) {
          const int f = (e + 1) % 4;
          hit = segments_cross(s.ax, s.ay, s.bx, s.by, quad[e][0], quad[e][1], quad[f][0],
                               quad[f][1]);
        }
        if (hit) out.push_back(s.id);
      }
    }
  }
}

}  // namespace e2e::world
