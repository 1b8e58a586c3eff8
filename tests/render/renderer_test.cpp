#include "core/render/renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <thread>

#include "core/base/error.hpp"
#include "core/map/town_catalog.hpp"
#include "core/world/static_scene.hpp"

namespace e2e::render {
namespace {

using Image = std::vector<std::uint8_t>;

world::VehicleSnapshot vehicle_on_lane(const map::RoadNetwork& n, map::LaneId lane, double dist,
                                       int id, world::Rgb color) {
  const map::LanePoint lp = n.lane_point(lane, dist);
  world::VehicleSnapshot v;
  v.id = id;
  v.ego = id == 0;
  v.pose.position = {lp.center.x, lp.center.y, 0};
  v.pose.yaw = lp.heading;
  v.pose.rotation = {std::cos(lp.heading / 2), 0, 0, std::sin(lp.heading / 2)};
  v.color = color;
  return v;
}

// Small cameras keep the software rasteriser quick.
std::vector<CameraSpec> small_rig() {
  std::vector<CameraSpec> rig = paper_camera_rig();
  for (CameraSpec& c : rig) c.width = 160, c.height = 96;
  return rig;
}

struct Frame {
  std::vector<Image> images;
  std::vector<std::span<std::uint8_t>> spans;
  explicit Frame(const Renderer& r) {
    for (std::size_t i = 0; i < r.cameras().size(); ++i) images.emplace_back(r.image_bytes(i));
    for (Image& im : images) spans.emplace_back(im);
  }
};

class RendererTest : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    network_ = std::make_unique<map::RoadNetwork>(map::open_town("town2"));
    scene_ = std::make_unique<world::StaticScene>(world::build_static_scene(*network_, 7));
    RendererOptions options;
    options.cameras = small_rig();
    renderer_ = std::make_unique<Renderer>(*network_, *scene_, options);
  }
  static void TearDownTestSuite() {
    renderer_.reset();
    scene_.reset();
    network_.reset();
  }
  void SetUp() override { renderer_->set_weather(world::weather_by_name("ClearNoon")); }

  // The ego 12 m before the stop line of light 0's first incoming lane, every light red.
  static world::WorldSnapshot approach_light(std::size_t light, double before_m) {
    const map::TrafficLight& l = network_->traffic_lights()[light];
    const map::LaneId lane = l.incoming[0];
    world::WorldSnapshot s;
    s.vehicles.push_back(vehicle_on_lane(*network_, lane,
                                         std::max(0.0, network_->lane(lane).length - before_m), 0,
                                         {200, 200, 200}));
    s.lights.assign(network_->traffic_lights().size(), world::LightState::kRed);
    return s;
  }

  static std::unique_ptr<map::RoadNetwork> network_;
  static std::unique_ptr<world::StaticScene> scene_;
  static std::unique_ptr<Renderer> renderer_;
};

std::unique_ptr<map::RoadNetwork> RendererTest::network_;
std::unique_ptr<world::StaticScene> RendererTest::scene_;
std::unique_ptr<Renderer> RendererTest::renderer_;

std::array<int, 3> pixel(const Image& im, int width, int col, int row) {
  const std::size_t i = (static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                         static_cast<std::size_t>(col)) *
                        3;
  return {im[i], im[i + 1], im[i + 2]};
}

std::size_t differing_pixels(const Image& a, const Image& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 2 < a.size(); i += 3) {
    if (a[i] != b[i] || a[i + 1] != b[i + 1] || a[i + 2] != b[i + 2]) ++n;
  }
  return n;
}

TEST_F(RendererTest, RedLightAheadIsRedWhereTheLampProjects) {
  int checked = 0;
  for (const world::LightHead& head : scene_->light_heads) {
    world::WorldSnapshot s = approach_light(static_cast<std::size_t>(head.light), 14.0);
    const Eigen::Vector3d red_lamp(head.lamp.x, head.lamp.y, head.lamp.z + 0.32);
    // A narrow camera on the ego's roof, turned towards the head, magnifies the lamps.
    const world::Pose& ego = s.vehicles[0].pose;
    const Eigen::Vector3d local = rotation_of(ego).transpose() *
                                  (red_lamp - Eigen::Vector3d(ego.position.x, ego.position.y, 0));
    CameraSpec tele;
    tele.x = 2.0;
    tele.z = 1.4;
    tele.width = 128;
    tele.height = 96;
    tele.fov_deg = 20;
    tele.yaw_deg = std::atan2(local.y(), local.x() - tele.x) * 180 / std::numbers::pi;
    tele.pitch_deg = std::atan2(local.z() - tele.z, std::hypot(local.x() - tele.x, local.y())) *
                     180 / std::numbers::pi;
    const CameraView view = place_camera(tele, ego);
    const Eigen::Vector3d to_lamp = red_lamp - view.position;
    const Eigen::Vector3d faces(std::cos(head.facing), std::sin(head.facing), 0);
    if (faces.dot(to_lamp) > -0.7 * to_lamp.norm()) continue;  // seen from behind or the side
    const auto px = view.project(red_lamp);
    ASSERT_TRUE(px.has_value());
    const int col = static_cast<int>(px->x()), row = static_cast<int>(px->y());
    ASSERT_NEAR(col, tele.width / 2, 2);
    ASSERT_NEAR(row, tele.height / 2, 2);
    Image image(static_cast<std::size_t>(tele.width * tele.height * 3));
    renderer_->render_view(tele, s, image);
    const auto [r, g, b] = pixel(image, tele.width, col, row);
    EXPECT_GT(r, 180) << "light " << head.light << " at " << col << "," << row;
    EXPECT_GT(r, 2 * g + 20);
    EXPECT_GT(r, 2 * b + 20);
    // Green: the red lamp goes dark and the green one, 0.64 m lower, lights.
    s.lights.assign(s.lights.size(), world::LightState::kGreen);
    renderer_->render_view(tele, s, image);
    EXPECT_LT(pixel(image, tele.width, col, row)[0], 100);
    const auto green_px = view.project({head.lamp.x, head.lamp.y, head.lamp.z - 0.32});
    ASSERT_TRUE(green_px.has_value());
    const auto on =
        pixel(image, tele.width, static_cast<int>(green_px->x()), static_cast<int>(green_px->y()));
    EXPECT_GT(on[1], 180);
    EXPECT_GT(on[1], 2 * on[0]);
    if (++checked == 3) break;
  }
  EXPECT_EQ(checked, 3) << "too few light heads faced an approaching ego";
}

TEST_F(RendererTest, VehicleAheadCoversTheImageCentre) {
  world::WorldSnapshot empty = approach_light(0, 40.0);
  world::WorldSnapshot ahead = empty;
  const map::LaneId lane = network_->traffic_lights()[0].incoming[0];
  const double ego_dist = std::max(0.0, network_->lane(lane).length - 40.0);
  ahead.vehicles.push_back(vehicle_on_lane(*network_, lane, ego_dist + 9.0, 5, {20, 190, 30}));
  Frame a(*renderer_), b(*renderer_);
  renderer_->render(empty, a.spans);
  renderer_->render(ahead, b.spans);
  const int w = renderer_->cameras()[1].width, h = renderer_->cameras()[1].height;
  // A block around the centre of the centre camera shows the car, not what was behind it.
  int changed = 0, total = 0;
  for (int row = h / 2 - 1; row <= h / 2 + 8; ++row) {
    for (int col = w / 2 - 10; col <= w / 2 + 10; ++col) {
      const auto p = pixel(a.images[1], w, col, row), q = pixel(b.images[1], w, col, row);
      changed += std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) > 30;
      ++total;
    }
  }
  EXPECT_GT(changed, total * 9 / 10);
  // Its green paint shows below the centre (the body under the rear window).
  const auto body = pixel(b.images[1], w, w / 2, h / 2 + 14);
  EXPECT_GT(body[1], body[0] + 40) << body[0] << "," << body[1] << "," << body[2];
}

// Seen from straight above, a car darkens the road beside it on the side away from the sun (the
// town's shadow map has no vehicles: their shadows are drawn per frame), never on the sun's side,
// and casts nothing under clouds.
TEST_F(RendererTest, VehicleCastsASunShadowAwayFromTheSun) {
  CameraSpec top;
  top.x = 0;
  top.z = 14;
  top.width = 96;
  top.height = 96;
  top.fov_deg = 60;
  top.pitch_deg = -90;
  const map::RoadNetwork& n = *network_;
  // Pixels of the image that the car made darker by a fifth, outside the car's own outline: on
  // the side of the car away from the sun and on the sun's side.
  const auto shadow_pixels = [&](map::LaneId lane, const std::array<float, 3>& sun) {
    world::WorldSnapshot empty;
    empty.vehicles.push_back(vehicle_on_lane(n, lane, 15.0, 0, {200, 200, 200}));
    empty.vehicles[0].dimensions = {0.01, 0.01, 0.01};  // the camera's carrier: out of sight
    world::WorldSnapshot with_car = empty;
    with_car.vehicles.push_back(vehicle_on_lane(n, lane, 15.0, 4, {30, 30, 200}));
    Image a(96 * 96 * 3), b(96 * 96 * 3);
    renderer_->render_view(top, empty, a, 0);
    renderer_->render_view(top, with_car, b, 0);
    const CameraView view = place_camera(top, empty.vehicles[0].pose);
    const auto& p = with_car.vehicles[1].pose.position;
    const auto centre = view.project({p.x, p.y, 0});
    // The car's outline in the image: its box's corners projected, a pixel's margin around.
    const Eigen::Matrix3d body = rotation_of(with_car.vehicles[1].pose);
    Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d corner =
          Eigen::Vector3d(p.x, p.y, 0) +
          body * Eigen::Vector3d((c & 1) ? 2.3 : -2.3, (c & 2) ? 0.95 : -0.95, (c & 4) ? 1.5 : 0);
      const auto q = view.project(corner);
      lo = lo.cwiseMin(*q - Eigen::Vector2d(1.5, 1.5));
      hi = hi.cwiseMax(*q + Eigen::Vector2d(1.5, 1.5));
    }
    const auto towards =
        view.project({p.x + static_cast<double>(sun[0]), p.y + static_cast<double>(sun[1]), 0});
    std::array<int, 2> count{0, 0};  // away, towards the sun
    for (int row = 0; row < 96; ++row) {
      for (int col = 0; col < 96; ++col) {
        const auto before = pixel(a, 96, col, row), after = pixel(b, 96, col, row);
        if (col >= lo.x() && col <= hi.x() && row >= lo.y() && row <= hi.y()) continue;
        const int sb = before[0] + before[1] + before[2], sa = after[0] + after[1] + after[2];
        if (sa * 5 > sb * 4) continue;
        const Eigen::Vector2d d(col - centre->x(), row - centre->y());
        const Eigen::Vector2d s(towards->x() - centre->x(), towards->y() - centre->y());
        ++count[d.dot(s) > 0 ? 1 : 0];
      }
    }
    return count;
  };
  int lanes = 0, shaded = 0;
  for (map::LaneId lane = 0; lane < static_cast<map::LaneId>(n.lanes().size()) && lanes < 6;
       lane += 3) {
    if (n.lane(lane).length < 30) continue;
    ++lanes;
    const auto [away, sunward] = shadow_pixels(lane, renderer_->weather().sun_direction);
    EXPECT_LE(sunward, 3) << "lane " << lane;
    shaded += away >= 25;  // the shadow beside a car at noon: about 100 pixels on open road
  }
  EXPECT_GE(shaded, lanes / 2) << "of " << lanes << " lanes";
  renderer_->set_weather(world::weather_by_name("CloudyNoon"));
  const auto [away, sunward] = shadow_pixels(0, renderer_->weather().sun_direction);
  EXPECT_EQ(away + sunward, 0);
}

// Tiles beyond detail_range_m draw without thin casters, lamps and paint: fewer triangles, and
// the near street looks the same.
TEST_F(RendererTest, DistantTilesDrawWithoutTheirThinDetail) {
  RendererOptions all;
  all.cameras = small_rig();
  all.detail_range_m = 1e6;
  Renderer everything(*network_, *scene_, all);
  everything.set_weather(world::weather_by_name("ClearNoon"));
  const world::WorldSnapshot s = approach_light(0, 40.0);
  Frame a(*renderer_), b(everything);
  renderer_->render(s, a.spans);
  everything.render(s, b.spans);
  EXPECT_LT(renderer_->stats().triangles_drawn, everything.stats().triangles_drawn);
  // The lower half of the centre camera (the street within some 10 m) is the same.
  const int w = renderer_->cameras()[1].width, h = renderer_->cameras()[1].height;
  const auto lower = [&](const Image& im) {
    return Image(im.begin() + static_cast<std::ptrdiff_t>(w * 3 * (h * 3 / 4)), im.end());
  };
  EXPECT_EQ(differing_pixels(lower(a.images[1]), lower(b.images[1])), 0u);
}

TEST_F(RendererTest, SameStateRendersBitIdenticalImages) {
  world::WorldSnapshot s = approach_light(1, 30.0);
  s.vehicles.push_back(s.vehicles[0]);
  s.vehicles[1].ego = false;
  s.vehicles[1].id = 3;
  s.vehicles[1].pose.position.x += 3;
  Frame a(*renderer_), b(*renderer_), c(*renderer_);
  renderer_->render(s, a.spans);
  renderer_->render(approach_light(2, 20.0), c.spans);
  renderer_->render(s, b.spans);
  for (std::size_t i = 0; i < a.images.size(); ++i) EXPECT_EQ(a.images[i], b.images[i]);
  EXPECT_NE(a.images[1], c.images[1]);
}

TEST_F(RendererTest, EveryWeatherRendersADifferentImage) {
  const world::WorldSnapshot s = approach_light(3, 25.0);
  std::vector<Image> centre;
  for (const world::WeatherPreset& w : world::kWeatherPresets) {
    renderer_->set_weather(w);
    Frame f(*renderer_);
    renderer_->render(s, f.spans);
    centre.push_back(f.images[1]);
  }
  for (std::size_t i = 0; i < centre.size(); ++i) {
    for (std::size_t j = i + 1; j < centre.size(); ++j) {
      EXPECT_GT(differing_pixels(centre[i], centre[j]), centre[i].size() / 3 / 10)
          << world::kWeatherPresets[i].name << " vs " << world::kWeatherPresets[j].name;
    }
  }
}

TEST_F(RendererTest, PipelinedFramesMatchSynchronousOnes) {
  const world::WorldSnapshot s1 = approach_light(4, 30.0), s2 = approach_light(5, 30.0);
  Frame sync1(*renderer_), sync2(*renderer_), pipe1(*renderer_), pipe2(*renderer_);
  renderer_->render(s1, sync1.spans);
  renderer_->render(s2, sync2.spans);
  renderer_->begin_frame(s1);
  renderer_->begin_frame(s2);
  EXPECT_EQ(renderer_->frames_in_flight(), 2);
  try {
    renderer_->begin_frame(s1);
    ADD_FAILURE() << "a third frame in flight must be refused";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kBadState);
  }
  // A chase view in between does not disturb the frames in flight.
  Image chase(static_cast<std::size_t>(chase_camera(64, 36).width * 36 * 3));
  renderer_->render_view(chase_camera(64, 36), s1, chase);
  renderer_->finish_frame(pipe1.spans);
  renderer_->finish_frame(pipe2.spans);
  EXPECT_EQ(pipe1.images, sync1.images);
  EXPECT_EQ(pipe2.images, sync2.images);
  try {
    renderer_->finish_frame(pipe1.spans);
    ADD_FAILURE() << "finishing with nothing begun must be refused";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kBadState);
  }
}

TEST_F(RendererTest, WrongBuffersAndSnapshotsAreRefused) {
  const world::WorldSnapshot s = approach_light(0, 20.0);
  Frame f(*renderer_);
  std::vector<std::span<std::uint8_t>> two(f.spans.begin(), f.spans.begin() + 2);
  renderer_->begin_frame(s);
  EXPECT_THROW(renderer_->finish_frame(two), Error);
  Image small(10);
  std::vector<std::span<std::uint8_t>> bad = f.spans;
  bad[2] = small;
  try {
    renderer_->finish_frame(bad);
    ADD_FAILURE() << "a short image must be refused";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArg);
    EXPECT_NE(std::string(e.what()).find("image 2 ('right') has 10 bytes"), std::string::npos);
  }
  renderer_->finish_frame(f.spans);  // the frame was kept for a correct call
  world::WorldSnapshot no_ego = s;
  no_ego.vehicles[0].ego = false;
  EXPECT_THROW(renderer_->begin_frame(no_ego), Error);
  EXPECT_EQ(renderer_->frames_in_flight(), 0);
  EXPECT_THROW(renderer_->render_view(chase_camera(), s, small), Error);
}

TEST_F(RendererTest, ChaseViewShowsTheEgo) {
  world::WorldSnapshot s = approach_light(0, 30.0);
  s.vehicles[0].color = {30, 40, 220};
  const CameraSpec chase = chase_camera(128, 72);
  Image with(128 * 72 * 3), without(128 * 72 * 3);
  renderer_->render_view(chase, s, with);
  world::WorldSnapshot ghost = s;
  ghost.vehicles.push_back(s.vehicles[0]);  // a chase camera on vehicle 9 in the ego's place
  ghost.vehicles.back().id = 9;
  ghost.vehicles.back().ego = false;
  ghost.vehicles[0].pose.position.x += 500;
  renderer_->render_view(chase, ghost, without, 9);
  const auto p = pixel(with, 128, 64, 58), q = pixel(without, 128, 64, 58);
  EXPECT_GT(p[2], p[0] + 60) << "the ego's blue body below the centre";
  EXPECT_EQ(p, q) << "the chase camera on vehicle 9 in the same place sees the same body";
}

TEST_F(RendererTest, RenderersInSeveralThreadsAgree) {
  const world::WorldSnapshot s = approach_light(2, 25.0);
  Frame reference(*renderer_);
  renderer_->render(s, reference.spans);
  std::vector<std::vector<Image>> results(2);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < results.size(); ++t) {
    threads.emplace_back([&, t] {
      RendererOptions options;
      options.cameras = small_rig();
      Renderer r(*network_, *scene_, options);
      Frame f(r);
      for (int k = 0; k < 3; ++k) r.render(s, f.spans);
      results[t] = f.images;
    });
  }
  for (std::thread& th : threads) th.join();
  for (const auto& images : results) EXPECT_EQ(images, reference.images);
}

}  // namespace
}  // namespace e2e::render
