#include "core/world/traffic_bodies.hpp"

#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <numbers>

#include "core/world/angle.hpp"
#include "core/world/collision_groups.hpp"

namespace e2e::world {

namespace {

btScalar f(double v) {
  return static_cast<btScalar>(v);
}

btTransform pose(double x, double y, double yaw, double half_height) {
  btTransform t;
  t.setIdentity();
  t.setOrigin(btVector3(f(x), f(y), f(half_height)));
  t.setRotation(btQuaternion(btVector3(0, 0, 1), f(yaw)));
  return t;
}

// On a road with height: the box's centre half its height above the ground point along its
// tilted up axis; the box's x is forward, so nose up is a negative turn about its y.
btTransform pose(double x, double y, double z, double yaw, double pitch, double half_height) {
  if (z == 0 && pitch == 0) return pose(x, y, yaw, half_height);
  btTransform t;
  t.setIdentity();
  t.setRotation(btQuaternion(btVector3(0, 0, 1), f(yaw)) *
                btQuaternion(btVector3(0, 1, 0), f(-pitch)));
  t.setOrigin(btVector3(f(x), f(y), f(z)) + t.getBasis() * btVector3(0, 0, f(half_height)));
  return t;
}

}  // namespace

TrafficBodies::TrafficBodies(btDiscreteDynamicsWorld& world,
                             const std::vector<TrafficVehicle>& vehicles)
    : world_(world) {
  bodies_.resize(vehicles.size());
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    const TrafficVehicle& v = vehicles[i];
    Body& b = bodies_[i];
    b.shape = std::make_unique<btBoxShape>(
        btVector3(f(0.5 * v.dims.length), f(0.5 * v.dims.width), f(0.5 * v.dims.height)));
    b.motion = std::make_unique<btDefaultMotionState>(
        pose(v.x, v.y, v.z, v.yaw, v.pitch, 0.5 * v.dims.height));
    btRigidBody::btRigidBodyConstructionInfo info(0, b.motion.get(), b.shape.get());
    info.m_friction = 0.5f;
    b.body = std::make_unique<btRigidBody>(info);
    b.body->setCollisionFlags(b.body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    b.body->setActivationState(DISABLE_DEACTIVATION);
    b.body->setUserIndex(static_cast<int>(BodyKind::kTraffic));
    b.body->setUserIndex2(v.id);
    world_.addRigidBody(b.body.get(), kGroupTraffic, kGroupEgo);
  }
}

TrafficBodies::~TrafficBodies() {
  for (Body& b : bodies_) world_.removeRigidBody(b.body.get());
}

void TrafficBodies::move(const std::vector<TrafficVehicle>& vehicles, double fraction) {
  for (std::size_t i = 0; i < vehicles.size() && i < bodies_.size(); ++i) {
    const TrafficVehicle& v = vehicles[i];
    // A respawned vehicle jumps: no sweep across the town.
    const bool jumped = distance(v.x, v.y, v.prev_x, v.prev_y) > 5.0;
    const double u = jumped ? 1.0 : fraction;
    const double yaw = v.prev_yaw + u * wrap_angle(v.yaw - v.prev_yaw);
    bodies_[i].motion->setWorldTransform(
        pose(v.prev_x + u * (v.x - v.prev_x), v.prev_y + u * (v.y - v.prev_y),
             v.prev_z + u * (v.z - v.prev_z), yaw, v.prev_pitch + u * (v.pitch - v.prev_pitch),
             0.5 * v.dims.height));
  }
}

}  // namespace e2e::world
