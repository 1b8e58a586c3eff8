#pragma once
// One <geometry> record of a plan view as a curve parameterised by arc length ds in
// [0, length]: line and arc in closed form, the spiral (clothoid) and both polynomial kinds by
// Gauss-Legendre integration over precomputed knots, so an evaluation costs one short quadrature.
#include <vector>

#include "core/map/odr_model.hpp"
#include "core/map/road_network.hpp"

namespace e2e::map {

class PlanViewCurve {
 public:
  explicit PlanViewCurve(const odr::Geometry& g);

  // The point at arc length ds from the record's start (clamped to [0, length]).
  RefPoint at(double ds) const;
  double length() const { return g_.length; }

 private:
  struct Knot {
    double key;   // spiral: ds; polynomials: p
    double x, y;  // spiral: global position; polynomials: arc length from p = 0 in x
  };

  RefPoint spiral_at(double ds) const;
  RefPoint param_at(double ds) const;
  void build_spiral();
  void build_param();
  double speed(double p) const;  // |d(u,v)/dp|
  double arc_between(double p0, double p1) const;

  odr::Geometry g_;
  odr::Poly3 u_, v_;      // the curve in the local frame (poly3 becomes u = p, v = poly(p))
  double p_end_ = 1;      // the parameter at the record's end
  double arc_scale_ = 1;  // true arc length per unit of ds (corrects files whose length is off)
  std::vector<Knot> knots_;
};

}  // namespace e2e::map
