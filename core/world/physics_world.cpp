#include "core/world/physics_world.hpp"

#include <btBulletDynamicsCommon.h>

#include "core/world/collision_groups.hpp"

namespace e2e::world {

namespace {

std::unique_ptr<btRigidBody> static_body(const StaticCollider& c) {
  btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, c.shape.get());
  btTransform t;
  t.setIdentity();
  t.setOrigin(btVector3(static_cast<btScalar>(c.x), static_cast<btScalar>(c.y),
                        static_cast<btScalar>(c.z)));
  t.setRotation(btQuaternion(btVector3(0, 0, 1), static_cast<btScalar>(c.yaw)));
  info.m_startWorldTransform = t;
  info.m_friction = 0.8f;
  auto body = std::make_unique<btRigidBody>(info);
  body->forceActivationState(ISLAND_SLEEPING);
  body->setUserIndex(c.kind);
  body->setUserIndex2(c.index);
  return body;
}

}  // namespace

PhysicsWorld::PhysicsWorld(std::shared_ptr<const StaticColliders> statics)
    : statics_(std::move(statics)) {
  config_ = std::make_unique<btDefaultCollisionConfiguration>();
  dispatcher_ = std::make_unique<btCollisionDispatcher>(config_.get());
  broadphase_ = std::make_unique<btDbvtBroadphase>();
  solver_ = std::make_unique<btSequentialImpulseConstraintSolver>();
  world_ = std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(),
                                                     solver_.get(), config_.get());
  world_->setGravity(btVector3(0, 0, -9.81f));
  // Static bodies never move: keep their AABBs out of the per-step update.
  world_->setForceUpdateAllAabbs(false);
  for (const StaticCollider& c : statics_->ground()) {
    static_bodies_.push_back(static_body(c));
    world_->addRigidBody(static_bodies_.back().get(), kGroupGround, kGroupEgo);
  }
  for (const StaticCollider& c : statics_->solids()) {
    static_bodies_.push_back(static_body(c));
    world_->addRigidBody(static_bodies_.back().get(), kGroupStatic, kGroupEgo);
  }
}

PhysicsWorld::~PhysicsWorld() {
  for (auto& b : static_bodies_) world_->removeRigidBody(b.get());
}

void PhysicsWorld::step(double dt) {
  // maxSubSteps = 0: exactly one internal step of dt, no interpolation state.
  world_->stepSimulation(static_cast<btScalar>(dt), 0);
}

void PhysicsWorld::ego_contacts(const btCollisionObject* ego, std::vector<EgoContact>& out) const {
  out.clear();
  const int n = dispatcher_->getNumManifolds();
  for (int i = 0; i < n; ++i) {
    const btPersistentManifold* m = dispatcher_->getManifoldByIndexInternal(i);
    const btCollisionObject* a = m->getBody0();
    const btCollisionObject* b = m->getBody1();
    if (a != ego && b != ego) continue;
    const btCollisionObject* other = a == ego ? b : a;
    EgoContact c;
    c.kind = other->getUserIndex();
    c.index = other->getUserIndex2();
    int touching = 0;
    for (int p = 0; p < m->getNumContacts(); ++p) {
      const btManifoldPoint& pt = m->getContactPoint(p);
      if (pt.getDistance() > 0.01f) continue;
      const btVector3 w = a == ego ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB();
      c.x += static_cast<double>(w.x());
      c.y += static_cast<double>(w.y());
      c.z += static_cast<double>(w.z());
      c.impulse += static_cast<double>(pt.getAppliedImpulse());
      ++touching;
    }
    if (touching == 0) continue;
    c.x /= touching;
    c.y /= touching;
    c.z /= touching;
    out.push_back(c);
  }
}

}  // namespace e2e::world
