#pragma once
// A road's reference line: its plan view's records joined by s.
#include <vector>

#include "core/map/odr_model.hpp"
#include "core/map/plan_view_curve.hpp"

namespace e2e::map {

class ReferenceLine {
 public:
  explicit ReferenceLine(const odr::Road& road);

  // Clamped to [0, road length]; past the end of the last record it stays at that end.
  RefPoint at(double s) const;
  // The s where each record starts, ascending.
  const std::vector<double>& record_starts() const { return starts_; }

 private:
  std::vector<double> starts_;
  std::vector<PlanViewCurve> curves_;
  double length_ = 0;
};

}  // namespace e2e::map
