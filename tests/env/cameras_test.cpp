// env::Cameras, the one pairing of a world with a renderer: the paper's rig or its centre camera,
// frames laid out camera after camera, the renderer rebuilt for another town (and only then),
// bad settings refused naming the field, and the frames-in-flight rules.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/base/error.hpp"
#include "core/env/cameras.hpp"
#include "core/env/env.hpp"
#include "tests/env/code_of.hpp"

namespace e2e::env {
namespace {

using testing::code_of;

EnvConfig with_cameras(const std::string& town, int count) {
  EnvConfig c;
  c.episode.town = town;
  c.episode.seed = 2;
  c.episode.vehicles = 0;
  c.cameras = paper_cameras(count, 96, 64);
  c.cameras.shadow_map_size = 0;
  return c;
}

TEST(Cameras, PaperCamerasAreTheRigOrItsCentre) {
  EXPECT_TRUE(paper_cameras(0).rig.empty());
  const CameraSettings three = paper_cameras(3);
  ASSERT_EQ(three.rig.size(), 3u);
  EXPECT_EQ(three.rig[1].name, "center");
  EXPECT_EQ(three.rig[0], render::paper_camera_rig()[0]);
  const CameraSettings one = paper_cameras(1, 64, 32, 60);
  ASSERT_EQ(one.rig.size(), 1u);
  EXPECT_EQ(one.rig[0].name, "center");
  EXPECT_EQ(one.rig[0].width, 64);
  EXPECT_EQ(one.rig[0].height, 32);
  EXPECT_DOUBLE_EQ(one.rig[0].fov_deg, 60);
  std::string message;
  EXPECT_EQ(code_of([] { paper_cameras(2); }, &message), ErrorCode::kInvalidArg);
  EXPECT_NE(message.find("got 2"), std::string::npos) << message;
}

TEST(Cameras, AFrameIsTheCamerasImagesOneAfterAnother) {
  Env env;
  env.reset(with_cameras("town2", 3));
  Cameras& cams = env.cameras();
  ASSERT_TRUE(cams.enabled());
  EXPECT_EQ(cams.count(), 3);
  EXPECT_EQ(cams.width(), 96);
  EXPECT_EQ(cams.height(), 64);
  EXPECT_EQ(cams.frame_bytes(), 3u * 96 * 64 * 3);
  std::vector<std::uint8_t> frame(cams.frame_bytes(), 0);
  cams.render(env.world(), frame);
  // Each camera drew something of its own: the left and right images differ from the centre.
  const std::size_t one = cams.image_bytes(0);
  const auto image = [&](int i) {
    return std::vector<std::uint8_t>(frame.begin() + i * static_cast<long>(one),
                                     frame.begin() + (i + 1) * static_cast<long>(one));
  };
  EXPECT_NE(image(0), image(1));
  EXPECT_NE(image(2), image(1));
  EXPECT_TRUE(std::any_of(frame.begin(), frame.end(), [](std::uint8_t v) { return v > 0; }));
  // The same state renders the same frame.
  std::vector<std::uint8_t> again(cams.frame_bytes(), 0);
  cams.render(env.world(), again);
  EXPECT_EQ(frame, again);
  std::vector<std::uint8_t> short_frame(cams.frame_bytes() - 1);
  cams.begin(env.world());
  EXPECT_EQ(code_of([&] { cams.finish(short_frame); }), ErrorCode::kInvalidArg);
}

TEST(Cameras, FramesInFlightFollowTheRenderersRules) {
  Env env;
  env.reset(with_cameras("town2", 1));
  Cameras& cams = env.cameras();
  std::vector<std::uint8_t> frame(cams.frame_bytes());
  std::string message;
  EXPECT_EQ(code_of([&] { cams.finish(frame); }, &message), ErrorCode::kBadState);
  EXPECT_NE(message.find("no frame in flight"), std::string::npos) << message;
  for (int i = 0; i < render::Renderer::kMaxFramesInFlight; ++i) {
    cams.begin(env.world());
    env.step_expert();
  }
  EXPECT_EQ(cams.frames_in_flight(), render::Renderer::kMaxFramesInFlight);
  EXPECT_EQ(code_of([&] { cams.begin(env.world()); }), ErrorCode::kBadState);
  // A reset drops the frames in flight.
  env.reset(with_cameras("town2", 1));
  EXPECT_EQ(env.cameras().frames_in_flight(), 0);
}

TEST(Cameras, ARenderPoseMovesTheEgoInPicturesOnly) {
  Env env;
  env.reset(with_cameras("town2", 1));
  Cameras& cams = env.cameras();
  std::vector<std::uint8_t> own(cams.frame_bytes()), moved(cams.frame_bytes());
  cams.render(env.world(), own);
  const world::Pose p = env.world().measurements().pose;
  cams.set_pose(p.position.x, p.position.y, p.yaw + 1.5);
  cams.render(env.world(), moved);
  EXPECT_NE(own, moved);
  EXPECT_DOUBLE_EQ(env.world().measurements().pose.yaw, p.yaw);
  cams.clear_pose();
  cams.render(env.world(), moved);
  EXPECT_EQ(own, moved);
  EXPECT_EQ(code_of([&] { cams.set_pose(0, 0, std::nan("")); }), ErrorCode::kInvalidArg);
}

TEST(Cameras, AnotherTownGetsItsOwnRenderer) {
  Env env;
  env.reset(with_cameras("town2", 1));
  std::vector<std::uint8_t> town2_frame(env.cameras().frame_bytes());
  env.cameras().render(env.world(), town2_frame);
  env.reset(with_cameras("town1", 1));
  std::vector<std::uint8_t> town1_frame(env.cameras().frame_bytes());
  env.cameras().render(env.world(), town1_frame);
  Env fresh;
  fresh.reset(with_cameras("town1", 1));
  std::vector<std::uint8_t> fresh_frame(fresh.cameras().frame_bytes());
  fresh.cameras().render(fresh.world(), fresh_frame);
  EXPECT_EQ(town1_frame, fresh_frame) << "the town1 frame was drawn with town2's meshes";
  EXPECT_NE(town1_frame, town2_frame);
}

TEST(Cameras, BadSettingsAreRefusedAndNoCamerasIsAState) {
  Env env;
  EnvConfig c = with_cameras("town2", 1);
  c.cameras.rig[0].width = 0;
  std::string message;
  EXPECT_EQ(code_of([&] { env.reset(c); }, &message), ErrorCode::kInvalidArg);
  EXPECT_NE(message.find("center"), std::string::npos) << message;
  c = with_cameras("town2", 1);
  c.cameras.egl_device = -2;
  EXPECT_EQ(code_of([&] { env.reset(c); }), ErrorCode::kInvalidArg);
  env.reset(with_cameras("town2", 0));
  EXPECT_FALSE(env.cameras().enabled());
  EXPECT_EQ(env.cameras().frame_bytes(), 0u);
  EXPECT_EQ(code_of([&] { env.cameras().begin(env.world()); }, &message), ErrorCode::kBadState);
  EXPECT_NE(message.find("renders no cameras"), std::string::npos) << message;
}

}  // namespace
}  // namespace e2e::env
