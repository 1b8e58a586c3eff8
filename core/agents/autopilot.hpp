#pragma once
// The data-collection expert: drives a World's route from privileged state (the map, the lights,
// the traffic), like CARLA's autopilot in the paper.
//
// Lateral: pure pursuit on the route's centre line from the rear axle, with a lookahead that grows
// with speed (lookahead_m + lookahead_s x speed), so tight junction turns are tracked closely and
// straights smoothly; it also steers back from recovery starts.
// Longitudinal: a target speed profile along the route, precomputed at reset (the speed limit
// minus speed_below_limit_kmh, and the comfortable speed of every curve ahead, reachable with
// comfortable braking), followed with IDM-style car following behind the nearest vehicle on the
// route ahead (or in the corridor in front of the car), with stop lines as standing obstacles: red
// always, yellow unless it cannot stop with yellow_max_decel, and a junction whose paths are held
// by conflicting traffic. The acceleration is turned into throttle or brake by a model of the car
// (feed-forward of drive force and resistances) plus a PI correction on the speed error.
#include <vector>

#include "core/world/vehicle_control.hpp"
#include "core/world/world.hpp"

namespace e2e::agents {

struct AutopilotParams {
  double speed_below_limit_kmh = 10.0;
  double lookahead_m = 3.0, lookahead_s = 0.45;
  double corner_cut_m2 = 2.0;     // aim this x curvature inside tight curves (0.3 m at R = 7 m)
  double lateral_accel = 2.0;     // m/s^2 in curves
  double comfort_decel = 2.5;     // m/s^2 for planned slowing
  double yellow_max_decel = 4.0;  // stop on yellow only if this suffices
  double stop_margin_m = 1.5;     // front bumper to stop line when stopped
  double time_headway_s = 1.5, min_gap_m = 4.0;
  double max_accel = 2.0;
  double speed_ki = 0.05;  // throttle per (m/s x s) of speed error
  bool decisive_stop = true;
  double coast_decel = 1.0;       // m/s^2 a stop needs before the expert lifts off the throttle
  double stop_start_decel = 5.5;  // m/s^2 a stop needs before the expert brakes
  double stop_decel = 6.0;        // m/s^2 at least, once braking for a stop
  double hold_brake = 1.0;        // at a standstill before a target
};

class Autopilot {
 public:
  explicit Autopilot(AutopilotParams params = {});

  // Precomputes the route's speed profile; call after every World::reset.
  void reset(const world::World& world);
  // The expert's command for the world's current state.
  world::VehicleControl control(const world::World& world);

  // The speed the expert aims for now, m/s (for tests and logs).
  double target_speed() const { return target_speed_; }
  // The distance from the front bumper to the nearest standing target's stop point (m), or a
  // large value without one; and whether a decisive stop is under way (tests, logs).
  double stop_gap() const { return stop_gap_; }
  bool stopping() const { return stopping_; }

 private:
  double profile_speed(double progress_m) const;
  double steer(const world::World& world) const;
  double desired_accel(const world::World& world);
  // The decisive stop: overrides the throttle (and raises the brake) of `out` while a standing
  // target is near.
  void stop_control(double v, world::VehicleControl& out, const world::VehicleParams& car);

  AutopilotParams params_;
  std::vector<double> profile_;  // target speed every kProfileStepM along the route
  double integral_ = 0;
  double target_speed_ = 0;
  int yellow_go_light_ = -1;    // a yellow it decided to pass
  int yellow_stop_light_ = -1;  // a yellow it decided to stop for
  double stop_gap_ = 1e9;
  bool stopping_ = false;
  double stopped_gap_ = 1e9;  // the stop gap when the car came to a standstill
};

}  // namespace e2e::agents
