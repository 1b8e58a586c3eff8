#pragma once
// A driver's command in CARLA's units, and how out-of-range commands are treated.
//
// Rules (the same for the ego's driver, the C ABI and Python): any NaN or infinite field is
// rejected with Error(kInvalidArg) naming the field; finite values out of range are clamped
// (steer to [-1, 1], throttle and brake to [0, 1]) and the clamped command is the one applied and
// reported. Throttle and brake together are allowed (brake wins while it is above throttle).
namespace e2e::world {

struct VehicleControl {
  double steer = 0;         // -1 full left .. +1 full right (CARLA: positive steers right)
  double throttle = 0;      // 0 .. 1
  double brake = 0;         // 0 .. 1
  bool reverse = false;     // throttle drives backwards
  bool hand_brake = false;  // locks the rear wheels
};

// The command as applied: clamped, or Error(kInvalidArg) for a non-finite field.
VehicleControl sanitize_control(const VehicleControl& control);

}  // namespace e2e::world
