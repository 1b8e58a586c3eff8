#include "core/render/polyline_simplify.hpp"

#include <cmath>

namespace e2e::render {

namespace {

double distance_to_segment(const map::Point2& p, const map::Point2& a, const map::Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

// Greedy: from each kept index, reach as far as the chord stays within tolerance.
template <typename Fits, typename Gap>
std::vector<std::size_t> simplify(std::size_t n, Fits fits, Gap gap, double max_gap) {
  std::vector<std::size_t> keep;
  if (n == 0) return keep;
  keep.push_back(0);
  std::size_t i = 0;
  while (i + 1 < n) {
    std::size_t j = i + 1;
    while (j + 1 < n && gap(i, j + 1) <= max_gap) {
      bool ok = true;
      for (std::size_t k = i + 1; k <= j && ok; ++k) ok = fits(i, j + 1, k);
      if (!ok) break;
      ++j;
    }
    keep.push_back(j);
    i = j;
  }
  return keep;
}

}  // namespace

std::vector<std::size_t> simplify_lane(const std::vector<map::LanePoint>& s, double tolerance,
                                       double max_gap) {
  const auto fits = [&](std::size_t a, std::size_t b, std::size_t k) {
    return distance_to_segment(s[k].left, s[a].left, s[b].left) <= tolerance &&
           distance_to_segment(s[k].right, s[a].right, s[b].right) <= tolerance;
  };
  const auto gap = [&](std::size_t a, std::size_t b) { return s[b].dist - s[a].dist; };
  return simplify(s.size(), fits, gap, max_gap);
}

std::vector<std::size_t> simplify_polyline(const std::vector<map::Point2>& p, double tolerance,
                                           double max_gap) {
  const auto fits = [&](std::size_t a, std::size_t b, std::size_t k) {
    return distance_to_segment(p[k], p[a], p[b]) <= tolerance;
  };
  const auto gap = [&](std::size_t a, std::size_t b) {
    return std::hypot(p[b].x - p[a].x, p[b].y - p[a].y);
  };
  return simplify(p.size(), fits, gap, max_gap);
}

}  // namespace e2e::render
