#pragma once
// The collision shapes of a StaticScene, built once per scene and shared by every PhysicsWorld
// made from it (shapes are immutable; each world adds its own collision objects): the ground
// plane, one triangle mesh with every sidewalk's top and walls (the walls are the curbs), and a
// convex shape per building, box and cylinder. Flat road surfaces get no shape: the ground plane is
// the road. On a network with relief the lane surfaces form one more triangle mesh (a road that
// climbs onto a bridge), in the ground group.
#include <memory>
#include <vector>

#include "core/world/static_scene.hpp"

class btCollisionShape;
class btTriangleMesh;

namespace e2e::world {

struct StaticCollider {
  std::shared_ptr<btCollisionShape> shape;
  double x = 0, y = 0, z = 0, yaw = 0;  // where the shape's frame lies
  int kind = 0;                         // BodyKind
  int index = 0;                        // into the scene's primitives of that kind
};

class StaticColliders {
 public:
  explicit StaticColliders(const StaticScene& scene);
  ~StaticColliders();
  StaticColliders(const StaticColliders&) = delete;
  StaticColliders& operator=(const StaticColliders&) = delete;

  // The ground plane and the sidewalk mesh (group kGroupGround) come first, then solids.
  const std::vector<StaticCollider>& ground() const { return ground_; }
  const std::vector<StaticCollider>& solids() const { return solids_; }

 private:
  std::unique_ptr<btTriangleMesh> sidewalk_mesh_, road_mesh_;
  std::vector<StaticCollider> ground_, solids_;
};

}  // namespace e2e::world
