#include "core/map/reference_line.hpp"

#include <algorithm>

namespace e2e::map {

ReferenceLine::ReferenceLine(const odr::Road& road) : length_(road.length) {
  starts_.reserve(road.plan_view.size());
  curves_.reserve(road.plan_view.size());
  for (const odr::Geometry& g : road.plan_view) {
    starts_.push_back(g.s);
    curves_.emplace_back(g);
  }
}

RefPoint ReferenceLine::at(double s) const {
  s = std::clamp(s, 0.0, length_);
  auto it = std::upper_bound(starts_.begin(), starts_.end(), s);
  const std::size_t i =
      it == starts_.begin() ? 0 : static_cast<std::size_t>(it - starts_.begin()) - 1;
  return curves_[i].at(s - starts_[i]);
}

}  // namespace e2e::map
