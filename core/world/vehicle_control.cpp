#include "core/world/vehicle_control.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/base/error.hpp"

namespace e2e::world {

namespace {

double finite(double v, const char* field) {
  if (!std::isfinite(v)) {
    fail(ErrorCode::kInvalidArg,
         std::string("control.") + field + ": must be a finite number, got " + std::to_string(v));
  }
  return v;
}

}  // namespace

VehicleControl sanitize_control(const VehicleControl& control) {
  VehicleControl c = control;
  c.steer = std::clamp(finite(control.steer, "steer"), -1.0, 1.0);
  c.throttle = std::clamp(finite(control.throttle, "throttle"), 0.0, 1.0);
  c.brake = std::clamp(finite(control.brake, "brake"), 0.0, 1.0);
  return c;
}

}  // namespace e2e::world
