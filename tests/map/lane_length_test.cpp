// lane_length_m against an independent computation straight from the file's lane sections: the
// centre line of a lane at lateral position t(s) off a reference line of curvature k(s) has speed
// sqrt((1 - k t)^2 + t'^2) per unit s, integrated here by Simpson's rule with this test's own
// width and offset evaluation, never touching the network's sampled lanes.
#include <gtest/gtest.h>

#include <cmath>

#include "map_test_support.hpp"

namespace e2e::map {
namespace {

double curvature_at(const odr::Road& road, double s) {
  const odr::Geometry* g = &road.plan_view.front();
  for (const odr::Geometry& h : road.plan_view)
    if (h.s <= s) g = &h;
  switch (g->kind) {
    case odr::GeometryKind::kLine:
      return 0;
    case odr::GeometryKind::kArc:
      return g->curvature;
    case odr::GeometryKind::kSpiral:
      return g->curv_start + (g->curv_end - g->curv_start) * (s - g->s) / g->length;
    default:
      ADD_FAILURE() << "road " << road.id << " uses a polynomial record";
      return 0;
  }
}

// Value and slope of the record in force, by a linear scan.
template <typename Records, typename Start>
void eval(const Records& records, double s, Start start, double* v, double* dv) {
  *v = *dv = 0;
  const odr::Poly3* poly = nullptr;
  double from = 0;
  for (const auto& r : records)
    if (start(r) <= s) {
      poly = &r.poly;
      from = start(r);
    }
  if (!poly) return;
  const double x = s - from;
  *v = poly->a + poly->b * x + poly->c * x * x + poly->d * x * x * x;
  *dv = poly->b + 2 * poly->c * x + 3 * poly->d * x * x;
}

double centre_t(const odr::Road& road, const odr::LaneSection& sec, int id, double s, double* dt) {
  double t, dtv;
  eval(
      road.lane_offsets, s, [](const odr::LaneOffset& o) { return o.s; }, &t, &dtv);
  const auto& side = id > 0 ? sec.left : sec.right;
  const double sign = id > 0 ? 1 : -1;
  for (const odr::Lane& lane : side) {
    const int n = std::abs(lane.id);
    if (n > std::abs(id)) continue;
    double w, dw;
    eval(
        lane.widths, s - sec.s, [](const odr::LaneWidth& x) { return x.s_offset; }, &w, &dw);
    const double share = n == std::abs(id) ? 0.5 : 1.0;
    t += sign * share * w;
    dtv += sign * share * dw;
  }
  *dt = dtv;
  return t;
}

double lane_length(const odr::Road& road, std::size_t k, int id) {
  const odr::LaneSection& sec = road.sections[k];
  const double s0 = sec.s;
  const double s1 = k + 1 < road.sections.size() ? road.sections[k + 1].s : road.length;
  const int n = 2 * static_cast<int>(std::ceil((s1 - s0) / 0.1));
  const double h = (s1 - s0) / n;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double s = s0 + i * h;
    double dt;
    const double t = centre_t(road, sec, id, s, &dt);
    const double f = std::hypot(1 - curvature_at(road, s) * t, dt);
    sum += f * (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2));
  }
  return sum * h / 3;
}

class LaneLength : public ::testing::TestWithParam<const char*> {};

TEST_P(LaneLength, AgreesWithIndependentIntegration) {
  E2E_REQUIRE_TOWN(GetParam());
  const RoadNetwork& net = test::town(GetParam());
  double expected = 0;
  int lanes = 0;
  for (const odr::Road& road : net.document().roads)
    for (std::size_t k = 0; k < road.sections.size(); ++k)
      for (const auto* side : {&road.sections[k].left, &road.sections[k].right})
        for (const odr::Lane& lane : *side)
          if (lane.type == odr::LaneType::kDriving) {
            expected += lane_length(road, k, lane.id);
            ++lanes;
          }
  EXPECT_EQ(net.stats().driving_lanes, lanes);
  EXPECT_NEAR(net.stats().lane_length_m, expected, 0.02 * expected);
  // In fact far closer than the acceptance asks.
  EXPECT_NEAR(net.stats().lane_length_m, expected, 1e-3 * expected);
  RecordProperty("lane_length_m", std::to_string(net.stats().lane_length_m));
  RecordProperty("independent_m", std::to_string(expected));
}

INSTANTIATE_TEST_SUITE_P(Map, LaneLength, ::testing::Values("Town01", "Town02"));

}  // namespace
}  // namespace e2e::map
