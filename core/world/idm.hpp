#pragma once
// The Intelligent Driver Model (Treiber, Hennecke, Helbing 2000): a car-following law that keeps a
// speed-dependent gap to the leader and approaches a desired speed; used by every traffic vehicle,
// with stop lines and yielding points as standing leaders.
namespace e2e::world {

struct IdmParams {
  double desired_speed = 10;   // v0, m/s
  double time_headway = 1.4;   // T, s
  double min_gap = 2.5;        // s0, m (bumper to bumper at standstill)
  double max_accel = 1.5;      // a, m/s^2
  double comfort_decel = 2.5;  // b, m/s^2
  double exponent = 4;         // delta
  double max_decel = 8.0;      // the most the tyres allow; the model's output is clamped to it
};

// Acceleration for speed v with a leader `gap` metres ahead (bumper to bumper) moving at
// leader_speed; gap < 0 or >= 1e9 means no leader.
double idm_acceleration(const IdmParams& p, double v, double gap, double leader_speed);

}  // namespace e2e::world
