#pragma once
// Bursts of steering and throttle noise added to the expert's command while recording, so the data
// shows recoveries (the paper; its authors' scripts: uniform noise of up to +/-0.4, throttle noise
// only above 10 km/h). A burst starts after a random quiet gap, lasts a random time and holds one
// random offset per channel that ramps in and out over ramp_s so the car is pushed, not jerked.
// The label to learn is always the expert's clean command; noisy() marks the frames where the
// applied command differs.
#include <cstdint>

#include "core/base/seeded_random.hpp"
#include "core/world/vehicle_control.hpp"

namespace e2e::agents {

struct NoiseParams {
  bool enabled = false;
  double max_steer = 0.4, max_throttle = 0.4;
  double min_gap_s = 4.0, max_gap_s = 10.0;  // quiet time between bursts
  double min_burst_s = 0.5, max_burst_s = 1.5;
  double ramp_s = 0.2;
  double throttle_min_speed_kmh = 10.0;
};

class NoiseInjector {
 public:
  // Error(kInvalidArg) for negative or non-finite amplitudes or times, or min above max.
  explicit NoiseInjector(NoiseParams params = {});
  void reset(std::uint64_t seed);
  // The command to apply this step (dt seconds) for the expert's `clean` one at `speed_kmh`.
  world::VehicleControl apply(const world::VehicleControl& clean, double speed_kmh, double dt);
  bool noisy() const { return noisy_; }

 private:
  NoiseParams params_;
  SeededRandom random_{0};
  double until_next_ = 0, burst_left_ = 0, burst_length_ = 0;
  double steer_ = 0, throttle_ = 0;
  bool noisy_ = false;
};

}  // namespace e2e::agents
