// Each plan view geometry kind against closed forms or an independent fine integration.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/map/plan_view_curve.hpp"
#include "core/map/reference_line.hpp"
#include "map_test_support.hpp"

namespace e2e::map {
namespace {

odr::Geometry start(double x, double y, double hdg, double length) {
  odr::Geometry g;
  g.x = x;
  g.y = y;
  g.hdg = hdg;
  g.length = length;
  return g;
}

// Position of a curve given by its heading function, by the midpoint rule with many steps: a
// different method from the Gauss-Legendre knots under test.
template <typename Heading>
Point2 integrate(Point2 p, double length, Heading heading) {
  const int n = 200000;
  const double h = length / n;
  for (int i = 0; i < n; ++i) {
    const double th = heading((i + 0.5) * h);
    p.x += h * std::cos(th);
    p.y += h * std::sin(th);
  }
  return p;
}

TEST(PlanViewCurve, LineIsStraight) {
  odr::Geometry g = start(3, -4, 0.7, 25);
  PlanViewCurve c(g);
  for (double ds : {0.0, 1.5, 12.0, 25.0}) {
    RefPoint p = c.at(ds);
    EXPECT_NEAR(p.x, 3 + ds * std::cos(0.7), 1e-12);
    EXPECT_NEAR(p.y, -4 + ds * std::sin(0.7), 1e-12);
    EXPECT_DOUBLE_EQ(p.hdg, 0.7);
    EXPECT_EQ(p.curvature, 0);
  }
}

TEST(PlanViewCurve, ArcFollowsItsCircle) {
  odr::Geometry g = start(1, 2, 0.3, 20);
  g.kind = odr::GeometryKind::kArc;
  g.curvature = -0.125;  // radius 8, turning right
  PlanViewCurve c(g);
  const double r = 1 / g.curvature;
  const double cx = 1 - r * std::sin(0.3), cy = 2 + r * std::cos(0.3);
  for (double ds : {0.0, 3.0, 10.0, 20.0}) {
    RefPoint p = c.at(ds);
    const double th = 0.3 + g.curvature * ds;
    EXPECT_NEAR(p.x, cx + r * std::sin(th), 1e-12);
    EXPECT_NEAR(p.y, cy - r * std::cos(th), 1e-12);
    EXPECT_NEAR(p.hdg, th, 1e-12);
    EXPECT_DOUBLE_EQ(p.curvature, g.curvature);
  }
}

TEST(PlanViewCurve, NearlyStraightArcMatchesLine) {
  odr::Geometry g = start(0, 0, 1.0, 100);
  g.kind = odr::GeometryKind::kArc;
  g.curvature = 1e-14;
  RefPoint p = PlanViewCurve(g).at(100);
  EXPECT_NEAR(p.x, 100 * std::cos(1.0), 1e-9);
  EXPECT_NEAR(p.y, 100 * std::sin(1.0), 1e-9);
}

TEST(PlanViewCurve, SpiralEndsAtItsCurvatureAndPosition) {
  odr::Geometry g = start(10, 5, -0.4, 35);
  g.kind = odr::GeometryKind::kSpiral;
  g.curv_start = 0.01;
  g.curv_end = 0.2;
  PlanViewCurve c(g);
  RefPoint end = c.at(g.length);
  EXPECT_NEAR(end.curvature, g.curv_end, 1e-12);
  const double rate = (g.curv_end - g.curv_start) / g.length;
  auto heading = [&](double s) { return g.hdg + g.curv_start * s + 0.5 * rate * s * s; };
  EXPECT_NEAR(end.hdg, heading(g.length), 1e-12);
  for (double ds : {7.3, 20.0, 35.0}) {
    const Point2 ref = integrate({g.x, g.y}, ds, heading);
    RefPoint p = c.at(ds);
    EXPECT_NEAR(p.x, ref.x, 1e-6) << ds;
    EXPECT_NEAR(p.y, ref.y, 1e-6) << ds;
  }
}

TEST(PlanViewCurve, SpiralWithConstantCurvatureIsAnArc) {
  odr::Geometry s = start(0, 0, 0.2, 30);
  s.kind = odr::GeometryKind::kSpiral;
  s.curv_start = s.curv_end = 0.05;
  odr::Geometry a = start(0, 0, 0.2, 30);
  a.kind = odr::GeometryKind::kArc;
  a.curvature = 0.05;
  RefPoint ps = PlanViewCurve(s).at(30), pa = PlanViewCurve(a).at(30);
  EXPECT_NEAR(ps.x, pa.x, 1e-9);
  EXPECT_NEAR(ps.y, pa.y, 1e-9);
}

TEST(PlanViewCurve, Poly3IsParameterisedByArcLength) {
  odr::Geometry g = start(2, 1, 0.5, 30);
  g.kind = odr::GeometryKind::kPoly3;
  g.poly3 = {0, 0, 0.01, -0.0002};
  PlanViewCurve c(g);
  double u_prev = 0;
  for (double ds : {5.0, 15.0, 30.0}) {
    RefPoint p = c.at(ds);
    // Back into the local frame: the point lies on v = poly(u) ...
    const double dx = p.x - g.x, dy = p.y - g.y;
    const double u = dx * std::cos(g.hdg) + dy * std::sin(g.hdg);
    const double v = -dx * std::sin(g.hdg) + dy * std::cos(g.hdg);
    EXPECT_NEAR(v, g.poly3.value(u), 1e-9);
    // ... at arc length ds from the start, by the midpoint rule over u.
    const int n = 100000;
    double arc = 0;
    for (int i = 0; i < n; ++i) arc += u / n * std::hypot(1.0, g.poly3.slope((i + 0.5) * u / n));
    EXPECT_NEAR(arc, ds, 1e-6);
    EXPECT_NEAR(p.hdg, g.hdg + std::atan(g.poly3.slope(u)), 1e-9);
    EXPECT_GT(u, u_prev);
    u_prev = u;
  }
}

TEST(PlanViewCurve, ParamPoly3StraightLineWithUnevenParameter) {
  // u(p) = L (p + p^2) / 2 runs along a line at uneven speed; the curve is still evaluated at
  // equal arc lengths, so ds metres along lands ds metres along the line.
  for (bool normalized : {true, false}) {
    const double L = 40;
    odr::Geometry g = start(-3, 7, 1.2, L);
    g.kind = odr::GeometryKind::kParamPoly3;
    g.p_range_normalized = normalized;
    const double P = normalized ? 1 : L;  // the parameter's range
    g.u = {0, L / 2 / P, L / 2 / (P * P), 0};
    g.v = {0, 0, 0, 0};
    PlanViewCurve c(g);
    for (double ds : {0.0, 4.0, 21.0, 40.0}) {
      RefPoint p = c.at(ds);
      EXPECT_NEAR(p.x, -3 + ds * std::cos(1.2), 1e-8) << normalized << " " << ds;
      EXPECT_NEAR(p.y, 7 + ds * std::sin(1.2), 1e-8) << normalized << " " << ds;
      EXPECT_NEAR(p.hdg, 1.2, 1e-12);
    }
  }
}

TEST(PlanViewCurve, ParamPoly3RangesAgree) {
  // The same curve written with either pRange: coefficients scale by powers of the length.
  const double L = 25;
  odr::Geometry n = start(5, 5, -0.3, L);
  n.kind = odr::GeometryKind::kParamPoly3;
  n.u = {0, 24, 0.5, -0.2};
  n.v = {0, 0, 3, -1};
  odr::Geometry a = n;
  a.p_range_normalized = false;
  a.u = {0, n.u.b / L, n.u.c / (L * L), n.u.d / (L * L * L)};
  a.v = {0, n.v.b / L, n.v.c / (L * L), n.v.d / (L * L * L)};
  PlanViewCurve cn(n), ca(a);
  for (double ds : {0.0, 6.0, 12.5, 25.0}) {
    RefPoint pn = cn.at(ds), pa = ca.at(ds);
    EXPECT_NEAR(pn.x, pa.x, 1e-9);
    EXPECT_NEAR(pn.y, pa.y, 1e-9);
    EXPECT_NEAR(pn.hdg, pa.hdg, 1e-9);
    EXPECT_NEAR(pn.curvature, pa.curvature, 1e-9);
  }
  // Its end is the polynomial's end, whatever the parameterisation.
  RefPoint end = cn.at(L);
  const double u = n.u.value(1), v = n.v.value(1);
  EXPECT_NEAR(end.x, 5 + u * std::cos(-0.3) - v * std::sin(-0.3), 1e-9);
  EXPECT_NEAR(end.y, 5 + u * std::sin(-0.3) + v * std::cos(-0.3), 1e-9);
}

TEST(PlanViewCurve, ParamPoly3CurvatureOfACircleArc) {
  // A quarter circle of radius 10 approximated by a cubic has curvature close to 0.1.
  odr::Geometry g = start(0, 0, 0, 15.708);
  g.kind = odr::GeometryKind::kParamPoly3;
  const double k = 0.5523 * 10;  // the standard cubic Bezier circle constant
  // Bezier control points (0,0), (k,0), (10,10-k), (10,10) in power form.
  g.u = {0, 3 * k, 3 * (10 - 2 * k), 3 * k - 20};
  g.v = {0, 0, 3 * (10 - k), 3 * k - 20};
  RefPoint mid = PlanViewCurve(g).at(g.length / 2);
  EXPECT_NEAR(mid.curvature, 0.1, 0.005);
  EXPECT_NEAR(mid.hdg, std::numbers::pi / 4, 0.01);
}

TEST(ReferenceLine, CarlaRecordsJoinUp) {
  E2E_REQUIRE_TOWN("Town01");
  const odr::Document& doc = test::town("Town01").document();
  for (const odr::Road& road : doc.roads) {
    ReferenceLine ref(road);
    for (std::size_t i = 1; i < road.plan_view.size(); ++i) {
      const odr::Geometry& g = road.plan_view[i];
      RefPoint end = PlanViewCurve(road.plan_view[i - 1]).at(road.plan_view[i - 1].length);
      EXPECT_NEAR(end.x, g.x, 2e-3) << "road " << road.id << " record " << i;
      EXPECT_NEAR(end.y, g.y, 2e-3) << "road " << road.id << " record " << i;
      EXPECT_NEAR(std::remainder(end.hdg - g.hdg, 2 * std::numbers::pi), 0, 1e-3);
      RefPoint at = ref.at(g.s);
      EXPECT_NEAR(at.x, g.x, 1e-9);
    }
  }
}

}  // namespace
}  // namespace e2e::map
