#pragma once
// The ego: a rigid chassis on Bullet's btRaycastVehicle (four ray-cast wheels with sprung,
// damped suspension and friction-limited tyres), driven by a VehicleControl through a steering
// actuator with a rate limit, Ackermann front wheels, a power-limited all-wheel drive, brakes,
// a hand brake on the rear wheels, aerodynamic drag and rolling resistance.
//
// Chassis frame (Bullet's raycast-vehicle convention): x right, y forward, z up, origin at the
// centre of mass. Poses given and returned here use the map's yaw (heading of the forward
// direction from the map's x axis).
#include <memory>

#include "core/world/vehicle_control.hpp"
#include "core/world/vehicle_params.hpp"
#include "core/world/world_snapshot.hpp"

class btCompoundShape;
class btBoxShape;
class btDiscreteDynamicsWorld;
class btRaycastVehicle;
class btRigidBody;
class btVehicleRaycaster;
class btCollisionObject;

namespace e2e::world {

class EgoVehicle {
 public:
  // Places the car at rest with its suspension at static equilibrium on a surface at `ground_z`
  // that rises by `pitch` (rad, + nose up) along the car's heading.
  EgoVehicle(btDiscreteDynamicsWorld& world, const VehicleParams& params, double x, double y,
             double yaw, double ground_z, double pitch = 0);
  ~EgoVehicle();
  EgoVehicle(const EgoVehicle&) = delete;
  EgoVehicle& operator=(const EgoVehicle&) = delete;

  // Holds until the next call; the control must be sanitized already.
  void set_control(const VehicleControl& control) { control_ = control; }
  const VehicleControl& control() const { return control_; }
  // Before each physics substep: moves the steering, sets drive and brake forces, adds drag.
  void apply(double dt);

  const btCollisionObject* body() const;
  const VehicleParams& params() const { return params_; }

  double x() const;
  double y() const;
  double yaw() const;
  double speed_mps() const;          // signed: negative when rolling backwards
  double yaw_rate() const;           // rad/s, + counter-clockwise
  double front_wheel_angle() const;  // mean of the front wheels, rad, + left
  // The bounding-box centre projected to the ground, as in VehicleSnapshot.
  Pose pose() const;
  void fill_snapshot(VehicleSnapshot& out) const;
  // The footprint's four corners (front-left, front-right, rear-right, rear-left) on the ground.
  void footprint(double (&xy)[4][2]) const;

 private:
  VehicleParams params_;
  btDiscreteDynamicsWorld& world_;
  std::unique_ptr<btBoxShape> box_;
  std::unique_ptr<btCompoundShape> shape_;
  std::unique_ptr<btRigidBody> chassis_;
  std::unique_ptr<btVehicleRaycaster> raycaster_;
  std::unique_ptr<btRaycastVehicle> vehicle_;
  VehicleControl control_;
  double wheel_angle_ = 0;  // of the steering actuator, rad, + left
};

}  // namespace e2e::world
