#include "core/render/camera_rig.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/base/error.hpp"

namespace e2e::render {
namespace {

world::Pose pose_at(double x, double y, double yaw) {
  world::Pose p;
  p.position = {x, y, 0};
  p.yaw = yaw;
  p.rotation = {std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)};
  return p;
}

TEST(CameraRig, PaperRigIsThreeForwardCameras) {
  const std::vector<CameraSpec> rig = paper_camera_rig();
  ASSERT_EQ(rig.size(), 3u);
  EXPECT_EQ(rig[0].name, "left");
  EXPECT_EQ(rig[1].name, "center");
  EXPECT_EQ(rig[2].name, "right");
  for (const CameraSpec& c : rig) {
    EXPECT_DOUBLE_EQ(c.x, 2.0);
    EXPECT_DOUBLE_EQ(c.z, 1.4);
    EXPECT_DOUBLE_EQ(c.fov_deg, 90.0);
    EXPECT_EQ(c.width, 300);
    EXPECT_EQ(c.height, 180);
    EXPECT_DOUBLE_EQ(c.yaw_deg, 0.0);
  }
  EXPECT_DOUBLE_EQ(rig[0].y, 1.0);  // left of the car is +y in the body frame
  EXPECT_DOUBLE_EQ(rig[2].y, -1.0);
}

TEST(CameraRig, PointStraightAheadLandsOnTheImageCentre) {
  const CameraView v = place_camera(paper_camera_rig()[1], pose_at(10, 20, 0));
  const auto px = v.project({10 + 2.0 + 30.0, 20, 1.4});
  ASSERT_TRUE(px.has_value());
  EXPECT_NEAR(px->x(), 150.0, 1e-9);
  EXPECT_NEAR(px->y(), 90.0, 1e-9);
}

TEST(CameraRig, KnownPointsLandOnExpectedPixels) {
  // 90 degrees over 300 pixels: fx = 150. A point 10 m ahead, 5 m to the left and 3 m above the
  // lens lands 75 px left of and 45 px above the centre.
  const double yaw = std::numbers::pi / 2;  // the car faces +y
  const CameraView v = place_camera(paper_camera_rig()[1], pose_at(0, 0, yaw));
  EXPECT_NEAR(v.fx, 150.0, 1e-9);
  // Forward is +y, left is -x.
  const auto px = v.project({-5.0, 2.0 + 10.0, 1.4 + 3.0});
  ASSERT_TRUE(px.has_value());
  EXPECT_NEAR(px->x(), 150.0 - 75.0, 1e-9);
  EXPECT_NEAR(px->y(), 90.0 - 45.0, 1e-9);
  // The left camera sits 1 m further left, so the same point is 1 m less to its left.
  const CameraView left = place_camera(paper_camera_rig()[0], pose_at(0, 0, yaw));
  const auto pl = left.project({-5.0, 12.0, 4.4});
  ASSERT_TRUE(pl.has_value());
  EXPECT_NEAR(pl->x(), 150.0 - 150.0 * 4.0 / 10.0, 1e-9);
  // Behind the camera there is no pixel.
  EXPECT_FALSE(v.project({0.0, -5.0, 1.4}).has_value());
}

TEST(CameraRig, ProjectionMatrixAgreesWithProject) {
  CameraSpec spec;
  spec.yaw_deg = 20;
  spec.pitch_deg = -7;
  spec.roll_deg = 3;
  spec.width = 320;
  spec.height = 200;
  spec.fov_deg = 70;
  world::Pose body = pose_at(3, -4, 0.7);
  body.position.z = 0.2;
  const CameraView v = place_camera(spec, body);
  const Eigen::Matrix4d m = v.view_projection();
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(20, 10, 2), Eigen::Vector3d(15, 3, -1), Eigen::Vector3d(30, 25, 6)}) {
    const auto px = v.project(p);
    ASSERT_TRUE(px.has_value());
    const Eigen::Vector4d clip = m * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
    // OpenGL rows count from the bottom; images from the top.
    const double col = (clip.x() / clip.w() * 0.5 + 0.5) * spec.width;
    const double row = (0.5 - clip.y() / clip.w() * 0.5) * spec.height;
    EXPECT_NEAR(px->x(), col, 1e-6);
    EXPECT_NEAR(px->y(), row, 1e-6);
  }
}

TEST(CameraRig, PitchUpMovesPointsDownTheImage) {
  CameraSpec spec;
  spec.pitch_deg = 10;
  const CameraView v = place_camera(spec, pose_at(0, 0, 0));
  const auto px = v.project({52.0, 0, 1.4});
  ASSERT_TRUE(px.has_value());
  EXPECT_GT(px->y(), 90.0 + 20.0);
  EXPECT_NEAR(px->x(), 150.0, 1e-9);
}

TEST(CameraRig, BadSpecsNameTheCameraAndField) {
  CameraSpec c;
  c.name = "wide";
  c.fov_deg = 179;
  try {
    check_camera(c);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArg);
    EXPECT_NE(std::string(e.what()).find("camera 'wide': fov_deg"), std::string::npos);
  }
  c = CameraSpec{};
  c.width = 0;
  EXPECT_THROW(check_camera(c), Error);
  c = CameraSpec{};
  c.near_m = 5;
  c.far_m = 1;
  EXPECT_THROW(check_camera(c), Error);
}

}  // namespace
}  // namespace e2e::render
