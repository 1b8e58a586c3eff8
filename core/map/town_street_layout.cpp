#include "core/map/town_street_layout.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "core/base/error.hpp"

namespace e2e::map {
namespace {

// Shortest road left between two junctions or corners, so that signs and lights have room.
constexpr double kMinRoadLength = 12.0;

std::vector<double> jittered_positions(int count, double extent, double jitter,
                                       SeededRandom& random) {
  std::vector<double> gaps(static_cast<std::size_t>(count - 1));
  double total = 0;
  for (double& gap : gaps) {
    gap = 1.0 + jitter * random.uniform(-1.0, 1.0);
    total += gap;
  }
  std::vector<double> positions{0.0};
  double at = 0;
  for (double gap : gaps) {
    at += gap * extent / total;
    positions.push_back(std::round(at * 2.0) / 2.0);  // half metres: tidy coordinates
  }
  positions.back() = extent;
  return positions;
}

bool aligned(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d u = b - a, v = c - b;
  return std::abs(u.x() * v.y() - u.y() * v.x()) < 1e-9 * u.norm() * v.norm();
}

// Room a point takes along each of its pieces.
double room_at(const StreetLayout& layout, const std::vector<std::vector<int>>& adjacent, int p,
               const TownSpec& spec) {
  const auto& n = adjacent[static_cast<std::size_t>(p)];
  if (n.size() >= 3) return junction_half_size(spec);
  if (n.size() == 2 && !aligned(layout.points[static_cast<std::size_t>(n[0])],
                                layout.points[static_cast<std::size_t>(p)],
                                layout.points[static_cast<std::size_t>(n[1])])) {
    return spec.corner_radius_m;
  }
  return 0.0;
}

int count_junctions(const std::vector<std::vector<int>>& adjacent) {
  return static_cast<int>(
      std::count_if(adjacent.begin(), adjacent.end(), [](const auto& n) { return n.size() >= 3; }));
}

bool connected(const std::vector<std::vector<int>>& adjacent) {
  std::size_t used = 0, start = adjacent.size();
  for (std::size_t p = 0; p < adjacent.size(); ++p) {
    if (adjacent[p].empty()) continue;
    ++used;
    if (start == adjacent.size()) start = p;
  }
  if (used == 0) return false;
  std::vector<bool> seen(adjacent.size(), false);
  std::vector<std::size_t> stack{start};
  seen[start] = true;
  std::size_t reached = 0;
  while (!stack.empty()) {
    const std::size_t p = stack.back();
    stack.pop_back();
    ++reached;
    for (int q : adjacent[p]) {
      if (!seen[static_cast<std::size_t>(q)]) {
        seen[static_cast<std::size_t>(q)] = true;
        stack.push_back(static_cast<std::size_t>(q));
      }
    }
  }
  return reached == used;
}

// Why a plan is unusable, or an empty string when it is fine.
std::string plan_problem(const StreetLayout& layout, const TownSpec& spec) {
  const auto adjacent = layout.neighbours();
  for (const auto& n : adjacent) {
    if (n.size() == 1) return "a dead end";
  }
  if (!connected(adjacent)) return "disconnected streets";
  const int junctions = count_junctions(adjacent);
  if (junctions < spec.min_junctions) {
    return std::to_string(junctions) + " junctions, fewer than min_junctions " +
           std::to_string(spec.min_junctions);
  }
  for (const auto& piece : layout.pieces) {
    const double length = (layout.points[static_cast<std::size_t>(piece[1])] -
                           layout.points[static_cast<std::size_t>(piece[0])])
                              .norm();
    const double room = room_at(layout, adjacent, piece[0], spec) +
                        room_at(layout, adjacent, piece[1], spec) + kMinRoadLength;
    if (length < room) {
      return "a street piece of " + std::to_string(length) +
             " m where junctions and corners need " + std::to_string(room) + " m";
    }
  }
  return {};
}

void check_spec(const TownSpec& spec) {
  const std::string where = "town spec '" + spec.name + "': ";
  require(spec.columns >= 2 && spec.rows >= 2, where + "columns and rows must be at least 2");
  require(spec.width_m > 0 && spec.height_m > 0, where + "width_m and height_m must be positive");
  require(spec.spacing_jitter >= 0 && spec.spacing_jitter < 1,
          where + "spacing_jitter must be in [0, 1)");
  require(spec.removed_streets >= 0, where + "removed_streets must not be negative");
  require(spec.lane_width_m > 0 && spec.shoulder_width_m >= 0 && spec.sidewalk_width_m > 0 &&
              spec.corner_clearance_m > 0,
          where + "lane, shoulder, sidewalk and clearance widths must be positive");
  const double outer = spec.lane_width_m + spec.shoulder_width_m + spec.sidewalk_width_m;
  require(spec.corner_radius_m > outer,
          where + "corner_radius_m must exceed the half road width " + std::to_string(outer));
  require(spec.approach_marking_m >= 0, where + "approach_marking_m must not be negative");
}

}  // namespace

std::vector<std::vector<int>> StreetLayout::neighbours() const {
  std::vector<std::vector<int>> adjacent(points.size());
  for (const auto& piece : pieces) {
    adjacent[static_cast<std::size_t>(piece[0])].push_back(piece[1]);
    adjacent[static_cast<std::size_t>(piece[1])].push_back(piece[0]);
  }
  for (auto& n : adjacent) std::sort(n.begin(), n.end());
  return adjacent;
}

StreetLayout make_street_layout(const TownSpec& spec, SeededRandom& random) {
  check_spec(spec);
  const auto xs = jittered_positions(spec.columns, spec.width_m, spec.spacing_jitter, random);
  const auto ys = jittered_positions(spec.rows, spec.height_m, spec.spacing_jitter, random);
  StreetLayout layout;
  const auto index = [&](int column, int row) { return row * spec.columns + column; };
  for (int row = 0; row < spec.rows; ++row) {
    for (int column = 0; column < spec.columns; ++column) {
      layout.points.emplace_back(xs[static_cast<std::size_t>(column)],
                                 ys[static_cast<std::size_t>(row)]);
    }
  }
  for (int row = 0; row < spec.rows; ++row) {
    for (int column = 0; column < spec.columns; ++column) {
      if (column + 1 < spec.columns)
        layout.pieces.push_back({index(column, row), index(column + 1, row)});
      if (row + 1 < spec.rows)
        layout.pieces.push_back({index(column, row), index(column, row + 1)});
    }
  }
  if (const std::string problem = plan_problem(layout, spec); !problem.empty()) {
    fail(ErrorCode::kInvalidArg, "town spec '" + spec.name + "': the full grid has " + problem);
  }
  // Try pieces in a seeded order; keep a removal only if the plan stays usable.
  std::vector<std::size_t> order(layout.pieces.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[random.index(i)]);
  std::set<std::size_t> removed;
  for (std::size_t candidate : order) {
    if (static_cast<int>(removed.size()) >= spec.removed_streets) break;
    StreetLayout trial;
    trial.points = layout.points;
    removed.insert(candidate);
    for (std::size_t i = 0; i < layout.pieces.size(); ++i) {
      if (!removed.count(i)) trial.pieces.push_back(layout.pieces[i]);
    }
    if (!plan_problem(trial, spec).empty()) removed.erase(candidate);
  }
  StreetLayout result;
  result.points = layout.points;
  for (std::size_t i = 0; i < layout.pieces.size(); ++i) {
    if (!removed.count(i)) result.pieces.push_back(layout.pieces[i]);
  }
  return result;
}

std::vector<std::vector<int>> trace_streets(const StreetLayout& layout) {
  const auto adjacent = layout.neighbours();
  std::set<std::pair<int, int>> walked;
  const auto walk = [&](int a, int b) { walked.insert({std::min(a, b), std::max(a, b)}); };
  const auto was_walked = [&](int a, int b) {
    return walked.count({std::min(a, b), std::max(a, b)}) > 0;
  };
  std::vector<std::vector<int>> streets;
  for (int start = 0; start < static_cast<int>(adjacent.size()); ++start) {
    if (adjacent[static_cast<std::size_t>(start)].size() < 3) continue;
    for (int first : adjacent[static_cast<std::size_t>(start)]) {
      if (was_walked(start, first)) continue;
      std::vector<int> street{start, first};
      walk(start, first);
      int previous = start, current = first;
      while (adjacent[static_cast<std::size_t>(current)].size() == 2) {
        const auto& n = adjacent[static_cast<std::size_t>(current)];
        const int next = n[0] == previous ? n[1] : n[0];
        walk(current, next);
        street.push_back(next);
        previous = current;
        current = next;
      }
      streets.push_back(std::move(street));
    }
  }
  return streets;
}

}  // namespace e2e::map
