// Paint on the road: the map's lane marks (solid and broken, single and double, white and
// yellow, at the width the file gives) and a stop line across every lane a traffic light stops.
#include <algorithm>
#include <cmath>

#include "core/render/polyline_simplify.hpp"
#include "core/render/scene_mesh_parts.hpp"

namespace e2e::render {

namespace {

// Broken lines: 3 m of paint every 9 m, as the map's top-down drawing uses.
constexpr double kDashM = 3.0, kDashPeriodM = 9.0;
constexpr double kMinWidthM = 0.10;
constexpr double kStopLineDepthM = 0.40;
const Rgb8 kWhite{225, 225, 220};
const Rgb8 kYellow{220, 175, 40};

Rgb8 paint_color(map::odr::MarkColor c) {
  return c == map::odr::MarkColor::kYellow || c == map::odr::MarkColor::kOrange ? kYellow : kWhite;
}

// A polyline shifted sideways (+ to the left of its direction), with mitred joints.
std::vector<map::Point2> offset_polyline(const std::vector<map::Point2>& p, double d) {
  std::vector<map::Point2> out(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const map::Point2& a = p[i > 0 ? i - 1 : i];
    const map::Point2& b = p[i + 1 < p.size() ? i + 1 : i];
    double tx = b.x - a.x, ty = b.y - a.y;
    const double len = std::hypot(tx, ty);
    if (len > 0) tx /= len, ty /= len;
    out[i] = {p[i].x - ty * d, p[i].y + tx * d};
  }
  return out;
}

// A strip of paint `width` wide centred on the polyline.
void paint_strip(const std::vector<map::Point2>& line, double width, Rgb8 rgb, MeshData& m) {
  if (line.size() < 2) return;
  const std::vector<map::Point2> left = offset_polyline(line, 0.5 * width);
  const std::vector<map::Point2> right = offset_polyline(line, -0.5 * width);
  const auto vertex = [&](const map::Point2& p) {
    return m.add(make_vertex({static_cast<float>(p.x), static_cast<float>(p.y), kPaintZ}, {0, 0, 1},
                             rgb, Surface::kMark));
  };
  std::uint32_t pl = vertex(left[0]), pr = vertex(right[0]);
  for (std::size_t i = 1; i < line.size(); ++i) {
    const std::uint32_t l = vertex(left[i]), r = vertex(right[i]);
    m.triangle(pr, r, l);
    m.triangle(pr, l, pl);
    pl = l;
    pr = r;
  }
}

map::Point2 lerp(const map::Point2& a, const map::Point2& b, double t) {
  return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t};
}

// The pieces of a polyline covered by dashes, measured along it from its start.
std::vector<std::vector<map::Point2>> dashes(const std::vector<map::Point2>& p) {
  std::vector<std::vector<map::Point2>> out;
  std::vector<map::Point2> current;
  double s = 0;
  const auto painted = [](double at) { return std::fmod(at, kDashPeriodM) < kDashM; };
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const double len = std::hypot(p[i + 1].x - p[i].x, p[i + 1].y - p[i].y);
    double t = 0;
    while (t < len) {
      const double phase = std::fmod(s + t, kDashPeriodM);
      const bool on = painted(s + t);
      const double boundary = on ? kDashM - phase : kDashPeriodM - phase;
      const double t_end = std::min(len, t + boundary);
      if (on) {
        if (current.empty()) current.push_back(lerp(p[i], p[i + 1], t / len));
        current.push_back(lerp(p[i], p[i + 1], t_end / len));
        if (t_end < len) {
          out.push_back(std::move(current));
          current.clear();
        }
      }
      t = t_end + 1e-9;
    }
    s += len;
  }
  if (current.size() >= 2) out.push_back(std::move(current));
  return out;
}

void paint_line(const std::vector<map::Point2>& line, bool broken, double width, Rgb8 rgb,
                MeshData& m) {
  if (broken) {
    for (const auto& dash : dashes(line)) paint_strip(dash, width, rgb, m);
    return;
  }
  std::vector<map::Point2> simple;
  for (std::size_t i : simplify_polyline(line, 0.01, 12.0)) simple.push_back(line[i]);
  paint_strip(simple, width, rgb, m);
}

void add_mark(const map::MarkLine& mark, MeshData& m) {
  using map::odr::MarkType;
  if (mark.points.size() < 2) return;
  const double w = std::max(mark.width, kMinWidthM);
  const Rgb8 rgb = paint_color(mark.color);
  // Double lines: the first named line is on the left of the polyline's direction (+s).
  const auto twin = [&](bool left_broken, bool right_broken) {
    paint_line(offset_polyline(mark.points, w), left_broken, w, rgb, m);
    paint_line(offset_polyline(mark.points, -w), right_broken, w, rgb, m);
  };
  switch (mark.type) {
    case MarkType::kNone:
    case MarkType::kGrass:
    case MarkType::kCurb:  // curbs are geometry (the sidewalk's wall)
      return;
    case MarkType::kBroken:
    case MarkType::kBottsDots:
      paint_line(mark.points, true, w, rgb, m);
      return;
    case MarkType::kSolidSolid:
      twin(false, false);
      return;
    case MarkType::kSolidBroken:
      twin(false, true);
      return;
    case MarkType::kBrokenSolid:
      twin(true, false);
      return;
    case MarkType::kBrokenBroken:
      twin(true, true);
      return;
    default:
      paint_line(mark.points, false, w, rgb, m);
      return;
  }
}

// Raises the paint made for a mark on a road with relief: each vertex takes the height of the
// nearest point of the mark's own polyline. Vertices come in order along the line, so the search
// starts where the last one ended and widens only when the neighbourhood holds nothing close.
void lift_to_mark(const map::MarkLine& mark, std::size_t first_vertex, MeshData& m) {
  const std::vector<map::Point2>& p = mark.points;
  const std::size_t segments = p.size() - 1;
  std::size_t cursor = 0;
  const auto nearest = [&](double x, double y, std::size_t from, std::size_t to, double* z) {
    double best = 1e300;
    for (std::size_t i = from; i < to; ++i) {
      const double dx = p[i + 1].x - p[i].x, dy = p[i + 1].y - p[i].y;
      const double len2 = dx * dx + dy * dy;
      const double u =
          len2 > 0 ? std::clamp(((x - p[i].x) * dx + (y - p[i].y) * dy) / len2, 0.0, 1.0) : 0.0;
      const double d = std::hypot(x - p[i].x - u * dx, y - p[i].y - u * dy);
      if (d < best) {
        best = d;
        cursor = i;
        *z = mark.z[i] + u * (mark.z[i + 1] - mark.z[i]);
      }
    }
    return best;
  };
  for (std::size_t v = first_vertex; v < m.vertices.size(); ++v) {
    const double x = static_cast<double>(m.vertices[v].position[0]);
    const double y = static_cast<double>(m.vertices[v].position[1]);
    double z = 0;
    const std::size_t from = cursor > 8 ? cursor - 8 : 0;
    if (nearest(x, y, from, std::min(segments, cursor + 9), &z) > 1.0)
      nearest(x, y, 0, segments, &z);
    m.vertices[v].position[2] += static_cast<float>(z);
  }
}

void add_stop_line(const map::StopLine& line, MeshData& m) {
  const double bx = -std::cos(line.heading) * kStopLineDepthM;
  const double by = -std::sin(line.heading) * kStopLineDepthM;
  const auto p = [](double x, double y) {
    return Vec3f{static_cast<float>(x), static_cast<float>(y), kPaintZ};
  };
  // Right then left at the line, then back from the line: counter-clockwise from above.
  add_quad(m, p(line.right.x + bx, line.right.y + by), p(line.right.x, line.right.y),
           p(line.left.x, line.left.y), p(line.left.x + bx, line.left.y + by), kWhite,
           Surface::kMark);
}

}  // namespace

void add_lane_marks(const map::RoadNetwork& network, TiledMeshBuilder& out) {
  for (const map::MarkLine& mark : network.marks()) {
    MeshData m;
    add_mark(mark, m);
    if (mark.z.size() == mark.points.size() && mark.points.size() >= 2) lift_to_mark(mark, 0, m);
    out.add(m, Layer::kPaint);
  }
  for (const map::TrafficLight& light : network.traffic_lights()) {
    MeshData m;
    for (const map::StopLine& line : light.stop_lines) add_stop_line(line, m);
    out.add(m, Layer::kPaint);
  }
}

}  // namespace e2e::render
