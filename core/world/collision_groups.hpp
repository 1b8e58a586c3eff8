#pragma once
// Bullet collision filter groups of the world's bodies and what identifies a body in a contact.
// Only the ego is dynamic; everything else is static or kinematic, and static/kinematic pairs are
// never tested, so the masks below only say what the ego touches and what its wheels stand on.
#include <cstdint>

namespace e2e::world {

enum CollisionGroup : int {
  kGroupGround = 1 << 0,   // the ground plane, sidewalks and raised roads: what wheels stand on
  kGroupStatic = 1 << 1,   // buildings, poles, posts, sign plates, light housings
  kGroupEgo = 1 << 2,      // the ego's chassis
  kGroupTraffic = 1 << 3,  // the traffic vehicles (kinematic)
};

// btCollisionObject::getUserIndex() of each body; getUserIndex2() is the index within its kind
// (StaticScene primitive index, or the traffic vehicle's id).
enum class BodyKind : int {
  kGround = 1,
  kSidewalks = 2,
  kExtrusion = 3,  // index into StaticScene::extrusions
  kBox = 4,        // index into StaticScene::boxes
  kCylinder = 5,   // index into StaticScene::cylinders
  kEgo = 6,
  kTraffic = 7,
  kRoadSurface = 8,  // the lane surfaces of a network with relief (a triangle mesh)
};

}  // namespace e2e::world
