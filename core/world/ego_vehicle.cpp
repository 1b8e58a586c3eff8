#include "core/world/ego_vehicle.hpp"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/world/collision_groups.hpp"

namespace e2e::world {

namespace {

constexpr double kGravity = 9.81;
constexpr double kAirDensity = 1.2;
constexpr double kDeg = std::numbers::pi / 180.0;
enum Wheel { kFrontLeft = 0, kFrontRight = 1, kRearLeft = 2, kRearRight = 3 };

btScalar f(double v) {
  return static_cast<btScalar>(v);
}
double d(btScalar v) {
  return static_cast<double>(v);
}

// Wheel rays see only what a car stands on (ground and sidewalks), never its own chassis or
// another car.
class GroundRaycaster : public btVehicleRaycaster {
 public:
  explicit GroundRaycaster(btDynamicsWorld& world) : world_(world) {}
  void* castRay(const btVector3& from, const btVector3& to,
                btVehicleRaycasterResult& result) override {
    btCollisionWorld::ClosestRayResultCallback hit(from, to);
    hit.m_collisionFilterGroup = kGroupEgo;
    hit.m_collisionFilterMask = kGroupGround;
    world_.rayTest(from, to, hit);
    if (!hit.hasHit()) return nullptr;
    const btRigidBody* body = btRigidBody::upcast(hit.m_collisionObject);
    if (body == nullptr) return nullptr;
    result.m_hitPointInWorld = hit.m_hitPointWorld;
    result.m_hitNormalInWorld = hit.m_hitNormalWorld.normalized();
    result.m_distFraction = hit.m_closestHitFraction;
    return const_cast<btRigidBody*>(body);
  }

 private:
  btDynamicsWorld& world_;
};

}  // namespace

EgoVehicle::EgoVehicle(btDiscreteDynamicsWorld& world, const VehicleParams& params, double x,
                       double y, double yaw, double ground_z, double pitch)
    : params_(params), world_(world) {
  const VehicleDimensions& dim = params_.dimensions;
  const double body_h = dim.height - params_.ground_clearance_m;
  box_ = std::make_unique<btBoxShape>(
      btVector3(f(0.5 * dim.width), f(0.5 * dim.length), f(0.5 * body_h)));
  shape_ = std::make_unique<btCompoundShape>();
  btTransform child;
  child.setIdentity();
  child.setOrigin(
      btVector3(0, 0, f(params_.ground_clearance_m + 0.5 * body_h - params_.cg_height_m)));
  shape_->addChildShape(child, box_.get());

  btVector3 inertia(0, 0, 0);
  box_->calculateLocalInertia(f(params_.mass_kg), inertia);
  btTransform start;
  start.setIdentity();
  start.setOrigin(btVector3(f(x), f(y), f(ground_z + params_.cg_height_m)));
  start.setRotation(btQuaternion(btVector3(0, 0, 1), f(yaw - 0.5 * std::numbers::pi)));
  if (pitch != 0) {
    // On a slope: the chassis tilts about its right axis (x) and its centre of mass stands
    // cg_height along the tilted up axis from the ground point.
    start.setRotation(start.getRotation() * btQuaternion(btVector3(1, 0, 0), f(pitch)));
    start.setOrigin(btVector3(f(x), f(y), f(ground_z)) +
                    start.getBasis() * btVector3(0, 0, f(params_.cg_height_m)));
  }
  btRigidBody::btRigidBodyConstructionInfo info(f(params_.mass_kg), nullptr, shape_.get(), inertia);
  info.m_startWorldTransform = start;
  info.m_friction = 0.5f;
  chassis_ = std::make_unique<btRigidBody>(info);
  chassis_->setActivationState(DISABLE_DEACTIVATION);
  chassis_->setUserIndex(static_cast<int>(BodyKind::kEgo));
  chassis_->setUserIndex2(0);
  world_.addRigidBody(chassis_.get(), kGroupEgo, kGroupGround | kGroupStatic | kGroupTraffic);

  btRaycastVehicle::btVehicleTuning tuning;
  tuning.m_suspensionStiffness = f(params_.suspension_stiffness);
  tuning.m_suspensionCompression = f(params_.damping_compression);
  tuning.m_suspensionDamping = f(params_.damping_relaxation);
  tuning.m_maxSuspensionTravelCm = f(100 * params_.suspension_travel_m);
  tuning.m_frictionSlip = f(params_.tyre_friction);
  tuning.m_maxSuspensionForce = f(4 * params_.mass_kg * kGravity);
  raycaster_ = std::make_unique<GroundRaycaster>(world_);
  vehicle_ = std::make_unique<btRaycastVehicle>(tuning, chassis_.get(), raycaster_.get());
  vehicle_->setCoordinateSystem(0, 2, 1);  // right x, up z, forward y

  // Connection height so that the wheels touch the ground at static equilibrium, where each
  // spring carries a quarter of the weight: compression = g / (4 x stiffness).
  const double static_compression = kGravity / (4 * params_.suspension_stiffness);
  const double connection_z =
      dim.wheel_radius + params_.suspension_rest_m - static_compression - params_.cg_height_m;
  const btVector3 down(0, 0, -1), axle(1, 0, 0);
  const double hx = 0.5 * dim.track, hy = 0.5 * dim.wheelbase;
  const double corners[4][2] = {{-hx, hy}, {hx, hy}, {-hx, -hy}, {hx, -hy}};
  for (int i = 0; i < 4; ++i) {
    btWheelInfo& w =
        vehicle_->addWheel(btVector3(f(corners[i][0]), f(corners[i][1]), f(connection_z)), down,
                           axle, f(params_.suspension_rest_m), f(dim.wheel_radius), tuning, i < 2);
    w.m_rollInfluence = f(params_.roll_influence);
  }
  vehicle_->resetSuspension();
  for (int i = 0; i < 4; ++i) {
    btWheelInfo& w = vehicle_->getWheelInfo(i);
    w.m_raycastInfo.m_suspensionLength = f(params_.suspension_rest_m - static_compression);
    vehicle_->updateWheelTransform(i, false);
  }
  world_.addAction(vehicle_.get());
}

EgoVehicle::~EgoVehicle() {
  world_.removeAction(vehicle_.get());
  world_.removeRigidBody(chassis_.get());
}

const btCollisionObject* EgoVehicle::body() const {
  return chassis_.get();
}

void EgoVehicle::apply(double dt) {
  const VehicleDimensions& dim = params_.dimensions;
  // Steering actuator: the inner front wheel's angle moves toward its target at a bounded rate.
  // CARLA's steer is + to the right; the map's angles are + to the left.
  const double max_angle = params_.max_wheel_angle_deg * kDeg;
  const double target = -control_.steer * max_angle;
  const double step = params_.steer_rate_deg_s * kDeg * dt;
  wheel_angle_ += std::clamp(target - wheel_angle_, -step, step);
  double inner = wheel_angle_, outer = wheel_angle_;
  if (std::abs(wheel_angle_) > 1e-6) {
    // Ackermann: both front wheels turn about one point on the rear axle's line.
    const double r = dim.wheelbase / std::tan(std::abs(wheel_angle_)) + 0.5 * dim.track;
    outer = std::copysign(std::atan(dim.wheelbase / (r + 0.5 * dim.track)), wheel_angle_);
  }
  const bool left = wheel_angle_ > 0;
  vehicle_->setSteeringValue(f(left ? inner : outer), kFrontLeft);
  vehicle_->setSteeringValue(f(left ? outer : inner), kFrontRight);

  const double v = speed_mps();
  double drive = 0, brake = 0;
  if (control_.brake > control_.throttle) {
    brake = control_.brake * params_.brake_force_n;
  } else if (control_.throttle > 0) {
    const double limit =
        std::min(params_.max_drive_force_n, params_.max_power_w / std::max(std::abs(v), 1.0));
    drive =
        control_.reverse ? -control_.throttle * params_.reverse_force_n : control_.throttle * limit;
  }
  // Bullet's brake is the largest impulse per step that the rolling constraint may apply.
  const double brake_impulse = 0.25 * brake * dt;
  const double hand_impulse = control_.hand_brake ? 0.5 * params_.hand_brake_force_n * dt : 0.0;
  for (int i = 0; i < 4; ++i) {
    const bool rear = i >= kRearLeft;
    const bool locked = rear && control_.hand_brake;
    vehicle_->applyEngineForce(f(locked ? 0.0 : 0.25 * drive), i);
    vehicle_->setBrake(f(locked ? std::max(brake_impulse, hand_impulse) : brake_impulse), i);
  }

  const btVector3 vel = chassis_->getLinearVelocity();
  const double vx = d(vel.x()), vy = d(vel.y());
  const double speed = std::hypot(vx, vy);
  const double drag = 0.5 * kAirDensity * params_.drag_area_m2 * speed;
  // Rolling resistance opposes the motion; tanh keeps it from chattering at standstill.
  const double roll =
      params_.rolling_resistance * params_.mass_kg * kGravity * std::tanh(speed / 0.3);
  const double ux = speed > 1e-6 ? vx / speed : 0.0, uy = speed > 1e-6 ? vy / speed : 0.0;
  chassis_->applyCentralForce(btVector3(f(-drag * vx - roll * ux), f(-drag * vy - roll * uy), 0));
}

double EgoVehicle::x() const {
  return d(chassis_->getCenterOfMassPosition().x());
}
double EgoVehicle::y() const {
  return d(chassis_->getCenterOfMassPosition().y());
}

double EgoVehicle::yaw() const {
  const btMatrix3x3& b = chassis_->getCenterOfMassTransform().getBasis();
  return std::atan2(d(b[1][1]), d(b[0][1]));
}

double EgoVehicle::speed_mps() const {
  const btMatrix3x3& b = chassis_->getCenterOfMassTransform().getBasis();
  const btVector3 fwd(b[0][1], b[1][1], b[2][1]);
  return d(chassis_->getLinearVelocity().dot(fwd));
}

double EgoVehicle::yaw_rate() const {
  return d(chassis_->getAngularVelocity().z());
}

double EgoVehicle::front_wheel_angle() const {
  return 0.5 *
         (d(vehicle_->getSteeringValue(kFrontLeft)) + d(vehicle_->getSteeringValue(kFrontRight)));
}

Pose EgoVehicle::pose() const {
  const btTransform& t = chassis_->getCenterOfMassTransform();
  const btVector3 ground = t(btVector3(0, 0, f(-params_.cg_height_m)));
  const btQuaternion q =
      t.getRotation() * btQuaternion(btVector3(0, 0, 1), f(0.5 * std::numbers::pi));
  Pose p;
  p.position = {d(ground.x()), d(ground.y()), d(ground.z())};
  p.rotation = {d(q.w()), d(q.x()), d(q.y()), d(q.z())};
  p.yaw = yaw();
  return p;
}

void EgoVehicle::fill_snapshot(VehicleSnapshot& out) const {
  out.id = 0;
  out.ego = true;
  out.pose = pose();
  out.dimensions = params_.dimensions;
  out.speed_mps = speed_mps();
  out.wheel_steer_rad = front_wheel_angle();
  out.wheel_spin_rad = d(vehicle_->getWheelInfo(kFrontLeft).m_rotation);
  out.braking = control_.brake > 0.05 || control_.hand_brake;
}

void EgoVehicle::footprint(double (&xy)[4][2]) const {
  const Pose p = pose();
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  const double hl = 0.5 * params_.dimensions.length, hw = 0.5 * params_.dimensions.width;
  const double local[4][2] = {{hl, hw}, {hl, -hw}, {-hl, -hw}, {-hl, hw}};
  for (int i = 0; i < 4; ++i) {
    xy[i][0] = p.position.x + c * local[i][0] - s * local[i][1];
    xy[i][1] = p.position.y + s * local[i][0] + c * local[i][1];
  }
}

}  // namespace e2e::world
