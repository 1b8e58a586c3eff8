// Posts and poles: traffic lights and speed signs where the map puts them (moved off the
// carriageway when a file places them on it), and street lamps along the sidewalks' outer edges.
#include <cmath>
#include <numbers>

#include "core/world/static_scene_parts.hpp"

namespace e2e::world {

namespace {

constexpr double kPostRadius = 0.1;
constexpr double kLightPostHeight = 3.0;
constexpr double kLightHousingHalf[3] = {0.18, 0.2, 0.5};  // depth, width, height
constexpr double kSignPostHeight = 2.0;
constexpr double kSignPlateHalf[3] = {0.03, 0.35, 0.35};
constexpr double kLampRadius = 0.09, kLampHeight = 6.0;
constexpr double kLampInsetM = 0.4;     // from the sidewalk's outer edge
constexpr double kFurnitureGapM = 3.0;  // lamps keep this far from other posts
constexpr double kCarriagewayClearM = 0.5;

const Rgb kPostColor{70, 72, 75};

double wrap(double a) {
  return std::remainder(a, 2 * std::numbers::pi);
}

// The point itself if it is clear of drivable lanes, else the first clear point stepping along
// `dir_yaw` (toward the curb side); the original point if none within 12 m.
map::Point2 off_carriageway(const map::RoadNetwork& network, map::Point2 p, double dir_yaw) {
  for (double d = 0; d <= 12.0; d += 0.25) {
    const map::Point2 q{p.x + d * std::cos(dir_yaw), p.y + d * std::sin(dir_yaw)};
    if (!near_lane(network, q.x, q.y, kCarriagewayClearM, map::LaneSet::kDrivable)) return q;
  }
  return p;
}

int add_post(StaticScene& scene, SceneKind kind, map::Point2 at, double base_z, double height) {
  Cylinder c;
  c.kind = kind;
  c.material = Material::kMetal;
  c.color = kPostColor;
  c.base = at;
  c.base_z = base_z;
  c.radius = kPostRadius;
  c.height = height;
  scene.cylinders.push_back(c);
  return static_cast<int>(scene.cylinders.size()) - 1;
}

int add_box(StaticScene& scene, SceneKind kind, Material material, Rgb color, Vec3 center,
            double yaw, const double (&half)[3]) {
  Box b;
  b.kind = kind;
  b.material = material;
  b.color = color;
  b.center = center;
  b.yaw = yaw;
  b.half_x = half[0];
  b.half_y = half[1];
  b.half_z = half[2];
  scene.boxes.push_back(b);
  return static_cast<int>(scene.boxes.size()) - 1;
}

void add_traffic_lights(const map::RoadNetwork& network, StaticScene& scene) {
  const auto& lights = network.traffic_lights();
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const map::TrafficLight& light = lights[i];
    // Traffic arrives along the stop line's heading; the lamps look back at it.
    const double traffic = light.stop_lines.empty() ? light.heading : light.stop_lines[0].heading;
    const double facing = wrap(traffic + std::numbers::pi);
    const map::Point2 at =
        off_carriageway(network, light.position, traffic - 0.5 * std::numbers::pi);
    const double z = surface_z(network, at.x, at.y);
    LightHead head;
    head.light = static_cast<int>(i);
    head.post = add_post(scene, SceneKind::kTrafficLightPost, at, z, kLightPostHeight);
    const Vec3 center{at.x, at.y, z + kLightPostHeight + kLightHousingHalf[2]};
    head.housing = add_box(scene, SceneKind::kTrafficLightHead, Material::kMetal, {30, 30, 30},
                           center, facing, kLightHousingHalf);
    head.lamp = {center.x + kLightHousingHalf[0] * std::cos(facing),
                 center.y + kLightHousingHalf[0] * std::sin(facing), center.z};
    head.facing = facing;
    scene.light_heads.push_back(head);
  }
}

// Heading of a lane at the sample nearest to a point.
double lane_heading_near(const map::Lane& lane, map::Point2 p) {
  double best = 1e300, heading = 0;
  for (const map::LanePoint& s : lane.samples) {
    const double d = std::hypot(s.center.x - p.x, s.center.y - p.y);
    if (d < best) best = d, heading = s.heading;
  }
  return heading;
}

void add_speed_signs(const map::RoadNetwork& network, StaticScene& scene) {
  const auto& signs = network.speed_signs();
  for (std::size_t i = 0; i < signs.size(); ++i) {
    const map::SpeedSign& sign = signs[i];
    const double traffic =
        sign.lanes.empty() ? 0.0 : lane_heading_near(network.lane(sign.lanes[0]), sign.position);
    const double facing = wrap(traffic + std::numbers::pi);
    const map::Point2 at =
        off_carriageway(network, sign.position, traffic - 0.5 * std::numbers::pi);
    const double z = surface_z(network, at.x, at.y);
    SignFace face;
    face.sign = static_cast<int>(i);
    face.kmh = sign.kmh;
    face.facing = facing;
    face.post = add_post(scene, SceneKind::kSignPost, at, z, kSignPostHeight);
    face.plate =
        add_box(scene, SceneKind::kSignPlate, Material::kSignFace, {235, 235, 235},
                {at.x, at.y, z + kSignPostHeight + kSignPlateHalf[2]}, facing, kSignPlateHalf);
    scene.sign_faces.push_back(face);
  }
}

bool far_from_posts(const StaticScene& scene, map::Point2 p) {
  for (const Cylinder& c : scene.cylinders) {
    if (std::hypot(c.base.x - p.x, c.base.y - p.y) < kFurnitureGapM) return false;
  }
  return true;
}

void add_street_lamps(const map::RoadNetwork& network, double spacing, StaticScene& scene) {
  for (const map::Lane& lane : network.lanes()) {
    if (lane.type != map::odr::LaneType::kSidewalk || lane.junction >= 0) continue;
    for (double d = 0.5 * spacing; d < lane.length; d += spacing) {
      const map::LanePoint lp = network.lane_point(lane.id, d);
      if (lp.width < 2 * kLampInsetM) continue;
      // A sidewalk's right border (seen in its driving direction) is its outer, building side.
      const double u = kLampInsetM / lp.width;
      const map::Point2 p{lp.right.x + u * (lp.left.x - lp.right.x),
                          lp.right.y + u * (lp.left.y - lp.right.y)};
      if (near_lane(network, p.x, p.y, 1.0, map::LaneSet::kDrivable)) continue;
      if (network.junction_at(p.x, p.y) >= 0 || !far_from_posts(scene, p)) continue;
      Cylinder c;
      c.kind = SceneKind::kPole;
      c.material = Material::kMetal;
      c.color = kPostColor;
      c.base = p;
      c.base_z = kSidewalkHeightM;
      c.radius = kLampRadius;
      c.height = kLampHeight;
      scene.cylinders.push_back(c);
    }
  }
}

}  // namespace

void add_street_furniture(const map::RoadNetwork& network, const StaticSceneOptions& options,
                          StaticScene& scene) {
  add_traffic_lights(network, scene);
  add_speed_signs(network, scene);
  if (options.street_lamps && options.lamp_spacing_m > 0) {
    add_street_lamps(network, options.lamp_spacing_m, scene);
  }
}

}  // namespace e2e::world
