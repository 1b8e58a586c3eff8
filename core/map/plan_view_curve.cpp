#include "core/map/plan_view_curve.hpp"

#include <algorithm>
#include <cmath>

namespace e2e::map {
namespace {

// 8-point Gauss-Legendre nodes and weights on [-1, 1]: exact for polynomials up to degree 15,
// which leaves the clothoid's cos/sin over a knot interval (heading change <= 0.5 rad) accurate
// to far below a micrometre.
constexpr double kGlX[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                            -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                            0.7966664774136267,  0.9602898564975363};
constexpr double kGlW[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                            0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                            0.2223810344533745, 0.1012285362903763};

// A cap on the knots per record so that hostile input (huge lengths) costs bounded memory.
constexpr double kMaxKnots = 200000;

// sin(x)/x, stable at 0.
double sinc(double x) {
  return std::abs(x) < 1e-4 ? 1 - x * x / 6 : std::sin(x) / x;
}

}  // namespace

PlanViewCurve::PlanViewCurve(const odr::Geometry& g) : g_(g) {
  if (g_.kind == odr::GeometryKind::kSpiral) build_spiral();
  if (g_.kind == odr::GeometryKind::kPoly3 || g_.kind == odr::GeometryKind::kParamPoly3)
    build_param();
}

RefPoint PlanViewCurve::at(double ds) const {
  ds = std::clamp(ds, 0.0, g_.length);
  switch (g_.kind) {
    case odr::GeometryKind::kLine:
      return {g_.x + std::cos(g_.hdg) * ds, g_.y + std::sin(g_.hdg) * ds, g_.hdg, 0};
    case odr::GeometryKind::kArc: {
      // The chord from the start has length ds*sinc(k*ds/2) and runs at the mean heading.
      const double k = g_.curvature;
      const double chord = ds * sinc(k * ds / 2);
      const double mid = g_.hdg + k * ds / 2;
      return {g_.x + chord * std::cos(mid), g_.y + chord * std::sin(mid), g_.hdg + k * ds, k};
    }
    case odr::GeometryKind::kSpiral:
      return spiral_at(ds);
    case odr::GeometryKind::kPoly3:
    case odr::GeometryKind::kParamPoly3:
      return param_at(ds);
  }
  return {g_.x, g_.y, g_.hdg, 0};
}

void PlanViewCurve::build_spiral() {
  const double kmax = std::max({std::abs(g_.curv_start), std::abs(g_.curv_end), 1e-9});
  const double h = std::max(std::min(1.0, 0.5 / kmax), g_.length / kMaxKnots);
  const double c = (g_.curv_end - g_.curv_start) / g_.length;
  auto heading = [&](double ds) { return g_.hdg + ds * (g_.curv_start + 0.5 * c * ds); };
  knots_.push_back({0, g_.x, g_.y});
  for (double a = 0; a < g_.length;) {
    const double b = std::min(g_.length, a + h);
    const double half = (b - a) / 2, mid = (a + b) / 2;
    double dx = 0, dy = 0;
    for (int i = 0; i < 8; ++i) {
      const double th = heading(mid + half * kGlX[i]);
      dx += kGlW[i] * std::cos(th);
      dy += kGlW[i] * std::sin(th);
    }
    knots_.push_back({b, knots_.back().x + dx * half, knots_.back().y + dy * half});
    a = b;
  }
}

RefPoint PlanViewCurve::spiral_at(double ds) const {
  const double c = (g_.curv_end - g_.curv_start) / g_.length;
  auto heading = [&](double t) { return g_.hdg + t * (g_.curv_start + 0.5 * c * t); };
  auto it = std::upper_bound(knots_.begin(), knots_.end(), ds,
                             [](double v, const Knot& k) { return v < k.key; });
  const Knot& k0 = *(it == knots_.begin() ? it : it - 1);
  const double half = (ds - k0.key) / 2, mid = (ds + k0.key) / 2;
  double dx = 0, dy = 0;
  for (int i = 0; i < 8; ++i) {
    const double th = heading(mid + half * kGlX[i]);
    dx += kGlW[i] * std::cos(th);
    dy += kGlW[i] * std::sin(th);
  }
  return {k0.x + dx * half, k0.y + dy * half, heading(ds), g_.curv_start + c * ds};
}

double PlanViewCurve::speed(double p) const {
  return std::hypot(u_.slope(p), v_.slope(p));
}

double PlanViewCurve::arc_between(double p0, double p1) const {
  const double half = (p1 - p0) / 2, mid = (p0 + p1) / 2;
  double sum = 0;
  for (int i = 0; i < 8; ++i) sum += kGlW[i] * speed(mid + half * kGlX[i]);
  return sum * half;
}

void PlanViewCurve::build_param() {
  if (g_.kind == odr::GeometryKind::kPoly3) {
    // v(u) in the local frame: u itself is the parameter, and since |(1, v')| >= 1 the record
    // ends at some u <= length, found below where the arc length reaches `length`.
    u_ = {0, 1, 0, 0};
    v_ = g_.poly3;
    p_end_ = g_.length;
  } else {
    u_ = g_.u;
    v_ = g_.v;
    p_end_ = g_.p_range_normalized ? 1.0 : g_.length;
  }
  const int n = static_cast<int>(std::clamp(std::ceil(g_.length / 0.25), 16.0, kMaxKnots));
  knots_.reserve(static_cast<std::size_t>(n) + 1);
  knots_.push_back({0, 0, 0});
  for (int i = 1; i <= n; ++i) {
    const double p0 = p_end_ * (i - 1) / n, p1 = p_end_ * i / n;
    knots_.push_back({p1, knots_.back().x + arc_between(p0, p1), 0});
  }
  double total = knots_.back().x;
  if (g_.kind == odr::GeometryKind::kPoly3 && total > g_.length) {
    // Cut the parameter range where the arc length equals the record's length.
    auto it = std::lower_bound(knots_.begin(), knots_.end(), g_.length,
                               [](const Knot& k, double v) { return k.x < v; });
    double p = it->key, arc = it->x;
    for (int iter = 0; iter < 30 && std::abs(arc - g_.length) > 1e-12; ++iter) {
      p = std::clamp(p - (arc - g_.length) / std::max(speed(p), 1e-12), (it - 1)->key, it->key);
      arc = (it - 1)->x + arc_between((it - 1)->key, p);
    }
    knots_.erase(it + 1, knots_.end());
    knots_.back() = {p, arc, 0};
    p_end_ = p;
    total = arc;
  }
  arc_scale_ = total > 1e-12 ? total / g_.length : 0;
}

RefPoint PlanViewCurve::param_at(double ds) const {
  double p = p_end_ * ds / g_.length;
  if (arc_scale_ > 0) {
    const double arc = ds * arc_scale_;
    auto it = std::upper_bound(knots_.begin(), knots_.end(), arc,
                               [](double v, const Knot& k) { return v < k.x; });
    if (it == knots_.end()) {
      p = knots_.back().key;
    } else {
      const Knot& lo = *(it == knots_.begin() ? it : it - 1);
      const Knot& hi = *it;
      const double span = hi.x - lo.x;
      p = span > 0 ? lo.key + (hi.key - lo.key) * (arc - lo.x) / span : lo.key;
      for (int iter = 0; iter < 8; ++iter) {
        const double err = lo.x + arc_between(lo.key, p) - arc;
        if (std::abs(err) < 1e-10) break;
        p = std::clamp(p - err / std::max(speed(p), 1e-12), lo.key, hi.key);
      }
    }
  }
  const double u = u_.value(p), v = v_.value(p);
  const double du = u_.slope(p), dv = v_.slope(p);
  const double ddu = 2 * u_.c + 6 * u_.d * p, ddv = 2 * v_.c + 6 * v_.d * p;
  const double sp2 = du * du + dv * dv;
  const double ch = std::cos(g_.hdg), sh = std::sin(g_.hdg);
  RefPoint r;
  r.x = g_.x + ch * u - sh * v;
  r.y = g_.y + sh * u + ch * v;
  r.hdg = g_.hdg + (sp2 > 0 ? std::atan2(dv, du) : 0.0);
  r.curvature = sp2 > 0 ? (du * ddv - dv * ddu) / (sp2 * std::sqrt(sp2)) : 0;
  return r;
}

}  // namespace e2e::map
