#include "core/world/static_colliders.hpp"

#include <btBulletCollisionCommon.h>

#include "core/world/collision_groups.hpp"

namespace e2e::world {

namespace {

btVector3 v3(double x, double y, double z) {
  return btVector3(static_cast<btScalar>(x), static_cast<btScalar>(y), static_cast<btScalar>(z));
}

// Top face and every wall of an extrusion, in world coordinates; `walls` false: the top only.
void add_to_mesh(const Extrusion& e, btTriangleMesh& mesh, bool walls = true) {
  const auto rise = [&e](std::size_t i) { return e.outline_z.empty() ? 0.0 : e.outline_z[i]; };
  const double z0 = e.base_z, z1 = e.base_z + e.height;
  for (const auto& t : e.triangles) {
    const auto& a = e.outline[t[0]];
    const auto& b = e.outline[t[1]];
    const auto& c = e.outline[t[2]];
    mesh.addTriangle(v3(a.x, a.y, z1 + rise(t[0])), v3(b.x, b.y, z1 + rise(t[1])),
                     v3(c.x, c.y, z1 + rise(t[2])));
  }
  const std::size_t n = e.outline.size();
  for (std::size_t i = 0; i < n && walls; ++i) {
    const std::size_t j = (i + 1) % n;
    const auto& a = e.outline[i];
    const auto& b = e.outline[j];
    if (std::abs(a.x - b.x) + std::abs(a.y - b.y) < 1e-6) continue;
    const double za = rise(i), zb = rise(j);
    mesh.addTriangle(v3(a.x, a.y, z0 + za), v3(b.x, b.y, z0 + zb), v3(b.x, b.y, z1 + zb));
    mesh.addTriangle(v3(a.x, a.y, z0 + za), v3(b.x, b.y, z1 + zb), v3(a.x, a.y, z1 + za));
  }
}

// A convex solid from an extrusion's outline, in a frame at its centroid on its base.
StaticCollider convex_extrusion(const Extrusion& e, int index) {
  double cx = 0, cy = 0;
  for (const auto& p : e.outline) cx += p.x, cy += p.y;
  cx /= static_cast<double>(e.outline.size());
  cy /= static_cast<double>(e.outline.size());
  auto hull = std::make_shared<btConvexHullShape>();
  for (const auto& p : e.outline) {
    hull->addPoint(v3(p.x - cx, p.y - cy, 0), false);
    hull->addPoint(v3(p.x - cx, p.y - cy, e.height), false);
  }
  hull->recalcLocalAabb();
  StaticCollider c;
  c.shape = hull;
  c.x = cx;
  c.y = cy;
  c.z = e.base_z;
  c.kind = static_cast<int>(BodyKind::kExtrusion);
  c.index = index;
  return c;
}

}  // namespace

StaticColliders::StaticColliders(const StaticScene& scene) {
  StaticCollider plane;
  plane.shape = std::make_shared<btStaticPlaneShape>(btVector3(0, 0, 1), btScalar(0));
  plane.kind = static_cast<int>(BodyKind::kGround);
  ground_.push_back(plane);

  sidewalk_mesh_ = std::make_unique<btTriangleMesh>();
  road_mesh_ = std::make_unique<btTriangleMesh>();
  for (std::size_t i = 0; i < scene.extrusions.size(); ++i) {
    const Extrusion& e = scene.extrusions[i];
    const bool lane_surface = e.kind == SceneKind::kRoad || e.kind == SceneKind::kJunction;
    if (lane_surface && !e.outline_z.empty()) {
      // A road with relief is no longer the ground plane: the wheels stand on its surface.
      add_to_mesh(e, *road_mesh_, false);
    } else if (e.kind == SceneKind::kSidewalk) {
      add_to_mesh(e, *sidewalk_mesh_);
    } else if (e.kind == SceneKind::kBuilding && e.height > 0) {
      solids_.push_back(convex_extrusion(e, static_cast<int>(i)));
    }
  }
  if (sidewalk_mesh_->getNumTriangles() > 0) {
    StaticCollider walks;
    walks.shape = std::make_shared<btBvhTriangleMeshShape>(sidewalk_mesh_.get(), true);
    walks.kind = static_cast<int>(BodyKind::kSidewalks);
    ground_.push_back(walks);
  }
  if (road_mesh_->getNumTriangles() > 0) {
    StaticCollider roads;
    roads.shape = std::make_shared<btBvhTriangleMeshShape>(road_mesh_.get(), true);
    roads.kind = static_cast<int>(BodyKind::kRoadSurface);
    ground_.push_back(roads);
  }
  for (std::size_t i = 0; i < scene.boxes.size(); ++i) {
    const Box& b = scene.boxes[i];
    StaticCollider c;
    c.shape = std::make_shared<btBoxShape>(v3(b.half_x, b.half_y, b.half_z));
    c.x = b.center.x;
    c.y = b.center.y;
    c.z = b.center.z;
    c.yaw = b.yaw;
    c.kind = static_cast<int>(BodyKind::kBox);
    c.index = static_cast<int>(i);
    solids_.push_back(c);
  }
  for (std::size_t i = 0; i < scene.cylinders.size(); ++i) {
    const Cylinder& cy = scene.cylinders[i];
    StaticCollider c;
    c.shape = std::make_shared<btCylinderShapeZ>(v3(cy.radius, cy.radius, 0.5 * cy.height));
    c.x = cy.base.x;
    c.y = cy.base.y;
    c.z = cy.base_z + 0.5 * cy.height;
    c.kind = static_cast<int>(BodyKind::kCylinder);
    c.index = static_cast<int>(i);
    solids_.push_back(c);
  }
}

// The mesh shape refers to sidewalk_mesh_, so the shapes go first.
StaticColliders::~StaticColliders() {
  ground_.clear();
  solids_.clear();
}

}  // namespace e2e::world
