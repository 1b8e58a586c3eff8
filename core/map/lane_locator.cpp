#include "core/map/lane_locator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace e2e::map {
namespace {

constexpr double kCellM = 2.0;
// The grid never has more cells than this, whatever the extent of the town.
constexpr double kMaxCells = 1 << 22;

double wrap(double a) {
  return std::remainder(a, 2 * std::numbers::pi);
}

}  // namespace

void LaneLocator::build(const std::vector<Lane>& lanes, bool drivable_only) {
  quads_.clear();
  has_height_ = false;
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
  double max_x = -min_x, max_y = -min_x;
  for (const Lane& lane : lanes) {
    if (drivable_only && !lane.drivable) continue;
    for (std::size_t i = 0; i + 1 < lane.samples.size(); ++i) {
      const LanePoint& a = lane.samples[i];
      const LanePoint& b = lane.samples[i + 1];
      // The forward normal of each cross-section line: the line runs from right to left border.
      auto forward = [](const LanePoint& p, double* qx, double* qy) {
        double dx = p.left.x - p.right.x, dy = p.left.y - p.right.y;
        const double len = std::hypot(dx, dy);
        if (len > 1e-9) {
          *qx = dy / len;
          *qy = -dx / len;
        } else {
          *qx = std::cos(p.heading);
          *qy = std::sin(p.heading);
        }
      };
      Quad q{};
      q.ax = a.center.x;
      q.ay = a.center.y;
      q.bx = b.center.x;
      q.by = b.center.y;
      forward(a, &q.qax, &q.qay);
      forward(b, &q.qbx, &q.qby);
      q.hwa = a.width / 2;
      q.hwb = b.width / 2;
      q.ha = a.heading;
      q.hb = b.heading;
      auto lean = [](const LanePoint& p) {
        return p.width > 1e-9 ? (p.z_left - p.z_right) / p.width : 0.0;
      };
      q.za = a.z;
      q.zb = b.z;
      q.la = lean(a);
      q.lb = lean(b);
      has_height_ = has_height_ || a.z != 0 || b.z != 0 || q.la != 0 || q.lb != 0;
      q.lane = lane.id;
      q.sample = static_cast<std::uint32_t>(i);
      quads_.push_back(q);
      for (const Point2& p : {a.left, a.right, b.left, b.right}) {
        min_x = std::min(min_x, p.x);
        min_y = std::min(min_y, p.y);
        max_x = std::max(max_x, p.x);
        max_y = std::max(max_y, p.y);
      }
    }
  }
  if (quads_.empty()) {
    nx_ = ny_ = 0;
    cell_start_.assign(1, 0);
    cell_items_.clear();
    return;
  }
  cell_ = kCellM;
  const double w = max_x - min_x, h = max_y - min_y;
  while ((w / cell_ + 1) * (h / cell_ + 1) > kMaxCells) cell_ *= 2;
  x0_ = min_x;
  y0_ = min_y;
  nx_ = static_cast<int>(w / cell_) + 1;
  ny_ = static_cast<int>(h / cell_) + 1;

  // Counting pass, then filling pass, into compressed rows.
  auto cell_range = [&](const Quad& q, int* x0, int* y0, int* x1, int* y1) {
    const double xs[4] = {q.ax - q.qay * q.hwa, q.ax + q.qay * q.hwa, q.bx - q.qby * q.hwb,
                          q.bx + q.qby * q.hwb};
    const double ys[4] = {q.ay + q.qax * q.hwa, q.ay - q.qax * q.hwa, q.by + q.qbx * q.hwb,
                          q.by - q.qbx * q.hwb};
    const double lx = *std::min_element(xs, xs + 4), hx = *std::max_element(xs, xs + 4);
    const double ly = *std::min_element(ys, ys + 4), hy = *std::max_element(ys, ys + 4);
    *x0 = std::clamp(static_cast<int>((lx - x0_) / cell_), 0, nx_ - 1);
    *x1 = std::clamp(static_cast<int>((hx - x0_) / cell_), 0, nx_ - 1);
    *y0 = std::clamp(static_cast<int>((ly - y0_) / cell_), 0, ny_ - 1);
    *y1 = std::clamp(static_cast<int>((hy - y0_) / cell_), 0, ny_ - 1);
  };
  const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  cell_start_.assign(cells + 1, 0);
  for (const Quad& q : quads_) {
    int x0, y0, x1, y1;
    cell_range(q, &x0, &y0, &x1, &y1);
    for (int cy = y0; cy <= y1; ++cy)
      for (int cx = x0; cx <= x1; ++cx)
        ++cell_start_[static_cast<std::size_t>(cy) * static_cast<std::size_t>(nx_) +
                      static_cast<std::size_t>(cx) + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.assign(cell_start_.back(), 0);
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < quads_.size(); ++i) {
    int x0, y0, x1, y1;
    cell_range(quads_[i], &x0, &y0, &x1, &y1);
    for (int cy = y0; cy <= y1; ++cy)
      for (int cx = x0; cx <= x1; ++cx)
        cell_items_[fill[static_cast<std::size_t>(cy) * static_cast<std::size_t>(nx_) +
                         static_cast<std::size_t>(cx)]++] = static_cast<std::uint32_t>(i);
  }
}

LocatorHit LaneLocator::probe(const Quad& q, double x, double y, double* outside) const {
  const double da = (x - q.ax) * q.qax + (y - q.ay) * q.qay;
  const double db = (x - q.bx) * q.qbx + (y - q.by) * q.qby;
  LocatorHit hit;
  hit.lane = q.lane;
  hit.sample = q.sample;
  // Between the two cross-section lines da >= 0 >= db; u interpolates between them.
  const double along = da >= 0 && db <= 0 ? 0 : (da < 0 ? -da : db);
  const double denom = da - db;
  hit.u = denom > 1e-12 ? std::clamp(da / denom, 0.0, 1.0) : 0.0;
  const double fx = q.ax + hit.u * (q.bx - q.ax), fy = q.ay + hit.u * (q.by - q.ay);
  double qx = q.qax + hit.u * (q.qbx - q.qax), qy = q.qay + hit.u * (q.qby - q.qay);
  const double ql = std::hypot(qx, qy);
  if (ql > 1e-12) {
    qx /= ql;
    qy /= ql;
  }
  // The left normal of the forward direction.
  hit.offset = (x - fx) * -qy + (y - fy) * qx;
  hit.half_width = q.hwa + hit.u * (q.hwb - q.hwa);
  hit.heading = wrap(q.ha + hit.u * wrap(q.hb - q.ha));
  hit.z = q.za + hit.u * (q.zb - q.za) + hit.offset * (q.la + hit.u * (q.lb - q.la));
  const double lateral = std::max(0.0, std::abs(hit.offset) - hit.half_width);
  hit.inside = along == 0 && lateral <= 1e-9;
  *outside = hit.inside ? 0 : std::hypot(along, lateral);
  return hit;
}

double LaneLocator::level_gap(const LocatorHit& hit, const double* z) const {
  if (z == nullptr || !has_height_) return 0;
  return std::max(0.0, std::abs(*z - hit.z) - kSameLevelM);
}

void LaneLocator::scan_cell(int cx, int cy, double x, double y, const double* z, LocatorHit* best,
                            double* best_outside) const {
  const std::size_t c =
      static_cast<std::size_t>(cy) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(cx);
  for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
    double outside;
    LocatorHit hit = probe(quads_[cell_items_[k]], x, y, &outside);
    const double gap = level_gap(hit, z);
    if (gap > 0) {
      outside = std::hypot(outside, gap);
      hit.inside = false;
    }
    if (outside < *best_outside) {
      *best = hit;
      *best_outside = outside;
    }
  }
}

LocatorHit LaneLocator::find(double x, double y, const double* yaw, const double* z) const {
  LocatorHit best;
  if (nx_ == 0 || !std::isfinite(x) || !std::isfinite(y)) return best;
  const double gx = (x - x0_) / cell_, gy = (y - y0_) / cell_;
  const double margin = kLocateRadiusM / cell_ + 1;
  if (gx < -margin || gy < -margin || gx > nx_ + margin || gy > ny_ + margin) return best;
  const bool in_grid = gx >= 0 && gy >= 0 && gx < nx_ && gy < ny_;
  const int cx = in_grid ? static_cast<int>(gx) : 0, cy = in_grid ? static_cast<int>(gy) : 0;
  if (in_grid) {
    // Among the lanes that contain the point, the best heading match (or the most central).
    double best_cost = std::numeric_limits<double>::infinity();
    const std::size_t c =
        static_cast<std::size_t>(cy) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(cx);
    for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
      const Quad& q = quads_[cell_items_[k]];
      const double da = (x - q.ax) * q.qax + (y - q.ay) * q.qay;
      if (da < 0) continue;
      const double db = (x - q.bx) * q.qbx + (y - q.by) * q.qby;
      if (db > 0) continue;
      double outside;
      const LocatorHit hit = probe(q, x, y, &outside);
      if (!hit.inside || level_gap(hit, z) > 0) continue;
      const double centrality = std::abs(hit.offset) / std::max(hit.half_width, 1e-9);
      const double cost = yaw ? std::abs(wrap(*yaw - hit.heading)) + 1e-3 * centrality : centrality;
      if (cost < best_cost) {
        best_cost = cost;
        best = hit;
      }
    }
    if (best.lane != kNoLane) return best;
  }
  // Off every lane: the nearest quadrilateral, searching rings of cells outward until no
  // unsearched cell can hold anything nearer.
  const int px = static_cast<int>(std::floor(gx)), py = static_cast<int>(std::floor(gy));
  const int max_ring = static_cast<int>(std::ceil(kLocateRadiusM / cell_)) + 1;
  double best_outside = std::numeric_limits<double>::infinity();
  for (int ring = 0; ring <= max_ring; ++ring) {
    for (int yy = py - ring; yy <= py + ring; ++yy) {
      if (yy < 0 || yy >= ny_) continue;
      const bool edge_row = yy == py - ring || yy == py + ring;
      for (int xx = px - ring; xx <= px + ring; xx += edge_row ? 1 : 2 * ring) {
        if (xx >= 0 && xx < nx_) scan_cell(xx, yy, x, y, z, &best, &best_outside);
        if (ring == 0) break;
      }
    }
    if (best_outside <= ring * cell_) break;
  }
  if (best_outside > kLocateRadiusM) return LocatorHit{};
  return best;
}

}  // namespace e2e::map
