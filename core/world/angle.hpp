#pragma once
// Angle wrapping for hot loops (std::remainder is a slow library call).
#include <cmath>
#include <numbers>

namespace e2e::world {

// a wrapped to [-pi, pi).
inline double wrap_angle(double a) {
  constexpr double kTwoPi = 2 * std::numbers::pi;
  return a - kTwoPi * std::floor((a + std::numbers::pi) / kTwoPi);
}

inline double distance(double ax, double ay, double bx, double by) {
  const double dx = ax - bx, dy = ay - by;
  return std::sqrt(dx * dx + dy * dy);
}

}  // namespace e2e::world
