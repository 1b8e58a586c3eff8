#pragma once
// Kinematic Bullet bodies for the traffic vehicles, so the ego really collides with them. Between
// two control steps each body moves along the straight line from its previous to its new pose,
// one piece per physics substep, which gives Bullet the body velocities its contacts need.
#include <memory>
#include <vector>

#include "core/world/traffic.hpp"

class btBoxShape;
class btDefaultMotionState;
class btDiscreteDynamicsWorld;
class btRigidBody;

namespace e2e::world {

class TrafficBodies {
 public:
  TrafficBodies(btDiscreteDynamicsWorld& world, const std::vector<TrafficVehicle>& vehicles);
  ~TrafficBodies();
  TrafficBodies(const TrafficBodies&) = delete;
  TrafficBodies& operator=(const TrafficBodies&) = delete;

  // Poses at `fraction` (0: previous control step, 1: now) of the way; before each substep.
  void move(const std::vector<TrafficVehicle>& vehicles, double fraction);

 private:
  struct Body {
    std::unique_ptr<btBoxShape> shape;
    std::unique_ptr<btDefaultMotionState> motion;
    std::unique_ptr<btRigidBody> body;
  };
  btDiscreteDynamicsWorld& world_;
  std::vector<Body> bodies_;
};

}  // namespace e2e::world
