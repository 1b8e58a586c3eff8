#pragma once
// One Bullet dynamics world: the static town from StaticColliders plus whatever bodies the episode
// adds (the ego, the traffic). A fresh PhysicsWorld per episode gives every episode the same
// solver and broadphase state, which is what makes episodes bit-identical for equal seeds.
// Time advances only through step(dt): one fixed internal step, no wall clock, no interpolation.
#include <memory>
#include <vector>

#include "core/world/static_colliders.hpp"

class btBroadphaseInterface;
class btCollisionDispatcher;
class btCollisionObject;
class btDefaultCollisionConfiguration;
class btDiscreteDynamicsWorld;
class btRigidBody;
class btSequentialImpulseConstraintSolver;

namespace e2e::world {

// A contact of the ego with another body during the last step.
struct EgoContact {
  int kind = 0;                // BodyKind of the other body
  int index = 0;               // its index within that kind
  double x = 0, y = 0, z = 0;  // contact point (world)
  double impulse = 0;          // normal impulse summed over the manifold's points, N s
};

class PhysicsWorld {
 public:
  explicit PhysicsWorld(std::shared_ptr<const StaticColliders> statics);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  btDiscreteDynamicsWorld& bullet() { return *world_; }

  // Advances by exactly dt seconds (one internal step).
  void step(double dt);

  // The ego's contacts after the last step, one per touching body, into a reused buffer.
  void ego_contacts(const btCollisionObject* ego, std::vector<EgoContact>& out) const;

 private:
  std::shared_ptr<const StaticColliders> statics_;
  std::unique_ptr<btDefaultCollisionConfiguration> config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  std::vector<std::unique_ptr<btRigidBody>> static_bodies_;
};

}  // namespace e2e::world
