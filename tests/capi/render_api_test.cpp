// The camera ABI through libe2edrive.so: frame layout and size queries, begin/finish order, the
// same state giving the same frame, weathers and poses changing it, chase pictures, step_many's
// frames matching single renders, and the documented errors (no cameras, bad settings, no EGL
// device). Small images keep the software rasteriser quick.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "e2e/e2e.h"

namespace {

constexpr int kWidth = 64, kHeight = 40;

e2e_world_params_t camera_params(uint64_t seed = 3, const char* weather = "ClearNoon") {
  e2e_world_params_t p;
  EXPECT_EQ(e2e_world_default_params(&p), E2E_OK);
  p.town = "town2";
  p.vehicles = 3;
  p.seed = seed;
  p.weather = weather;
  p.cameras = 3;
  p.camera_width = kWidth;
  p.camera_height = kHeight;
  return p;
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

using Frame = std::vector<uint8_t>;

class RenderApi : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_EQ(e2e_world_create(&world_), E2E_OK); }
  void TearDown() override { EXPECT_EQ(e2e_world_destroy(world_), E2E_OK); }
  void reset(const e2e_world_params_t& p) {
    ASSERT_EQ(e2e_world_reset(world_, &p), E2E_OK) << e2e_last_error();
  }
  Frame render() {
    Frame f(3 * kWidth * kHeight * 3);
    EXPECT_EQ(e2e_world_render_begin(world_), E2E_OK) << e2e_last_error();
    EXPECT_EQ(e2e_world_render_finish(world_, f.data(), f.size(), nullptr), E2E_OK)
        << e2e_last_error();
    return f;
  }
  e2e_world_t* world_ = nullptr;
};

}  // namespace

TEST_F(RenderApi, LayoutAndSizeQuery) {
  reset(camera_params());
  int32_t count = 0, height = 0, width = 0;
  size_t bytes = 0;
  ASSERT_EQ(e2e_world_camera_layout(world_, &count, &height, &width, &bytes), E2E_OK);
  EXPECT_EQ(count, 3);
  EXPECT_EQ(height, kHeight);
  EXPECT_EQ(width, kWidth);
  EXPECT_EQ(bytes, size_t{3} * kHeight * kWidth * 3);
  ASSERT_EQ(e2e_world_render_begin(world_), E2E_OK) << e2e_last_error();
  size_t needed = 0;
  ASSERT_EQ(e2e_world_render_finish(world_, nullptr, 0, &needed), E2E_OK);
  EXPECT_EQ(needed, bytes);
  int32_t in_flight = 0;
  ASSERT_EQ(e2e_world_render_frames_in_flight(world_, &in_flight), E2E_OK);
  EXPECT_EQ(in_flight, 1);  // a size query leaves the frame in flight
  Frame small(bytes - 1);
  EXPECT_EQ(e2e_world_render_finish(world_, small.data(), small.size(), nullptr),
            E2E_ERR_BUFFER_TOO_SMALL);
  EXPECT_TRUE(contains(e2e_last_error(), "3 x 40 x 64 x 3")) << e2e_last_error();
  Frame f(bytes);
  ASSERT_EQ(e2e_world_render_finish(world_, f.data(), f.size(), nullptr), E2E_OK);
  ASSERT_EQ(e2e_world_render_frames_in_flight(world_, &in_flight), E2E_OK);
  EXPECT_EQ(in_flight, 0);
  char device[512];
  ASSERT_EQ(e2e_world_render_device(world_, device, sizeof device, nullptr), E2E_OK);
  EXPECT_TRUE(contains(device, "EGL")) << device;
}

TEST_F(RenderApi, FrameOrderErrors) {
  reset(camera_params());
  Frame f(3 * kWidth * kHeight * 3);
  EXPECT_EQ(e2e_world_render_finish(world_, f.data(), f.size(), nullptr), E2E_ERR_BAD_STATE);
  EXPECT_TRUE(contains(e2e_last_error(), "no frame in flight")) << e2e_last_error();
  for (int i = 0; i < E2E_MAX_FRAMES_IN_FLIGHT; ++i) {
    ASSERT_EQ(e2e_world_render_begin(world_), E2E_OK) << e2e_last_error();
  }
  EXPECT_EQ(e2e_world_render_begin(world_), E2E_ERR_BAD_STATE);
  EXPECT_TRUE(contains(e2e_last_error(), "in flight already")) << e2e_last_error();
  reset(camera_params());  // drops them
  int32_t in_flight = -1;
  ASSERT_EQ(e2e_world_render_frames_in_flight(world_, &in_flight), E2E_OK);
  EXPECT_EQ(in_flight, 0);
}

TEST_F(RenderApi, SameStateSameFrameAndStepsOverlap) {
  reset(camera_params());
  const Frame a = render();
  const Frame b = render();
  EXPECT_EQ(a, b);
  // Begin, step while it renders, finish: the frame is the state it was begun with.
  ASSERT_EQ(e2e_world_render_begin(world_), E2E_OK);
  for (int i = 0; i < 5; ++i) ASSERT_EQ(e2e_world_step_expert(world_, nullptr, nullptr), E2E_OK);
  Frame c(a.size());
  ASSERT_EQ(e2e_world_render_finish(world_, c.data(), c.size(), nullptr), E2E_OK);
  EXPECT_EQ(c, a);
  bool varied = false;
  for (uint8_t v : a) varied = varied || v != a[0];
  EXPECT_TRUE(varied);
}

TEST_F(RenderApi, WeathersAndPosesChangeTheFrame) {
  reset(camera_params(3, "ClearNoon"));
  const Frame noon = render();
  reset(camera_params(3, "CloudySunset"));
  const Frame sunset = render();
  EXPECT_NE(noon, sunset);
  e2e_measurements_t m;
  m.struct_size = sizeof m;
  ASSERT_EQ(e2e_world_get_measurements(world_, &m), E2E_OK);
  ASSERT_EQ(e2e_world_set_render_pose(world_, 1, m.x, m.y, m.yaw + 3.14159), E2E_OK);
  const Frame turned = render();
  EXPECT_NE(turned, sunset);
  ASSERT_EQ(e2e_world_set_render_pose(world_, 0, 0, 0, 0), E2E_OK);
  EXPECT_EQ(render(), sunset);
  EXPECT_EQ(e2e_world_set_render_pose(world_, 1, 0, NAN, 0), E2E_ERR_INVALID_ARG);
}

TEST_F(RenderApi, ChasePicture) {
  reset(camera_params());
  size_t needed = 0;
  ASSERT_EQ(e2e_world_render_chase(world_, 80, 48, nullptr, 0, &needed), E2E_OK);
  EXPECT_EQ(needed, size_t{80} * 48 * 3);
  Frame f(needed);
  ASSERT_EQ(e2e_world_render_chase(world_, 80, 48, f.data(), f.size(), nullptr), E2E_OK)
      << e2e_last_error();
  bool varied = false;
  for (uint8_t v : f) varied = varied || v != f[0];
  EXPECT_TRUE(varied);
  EXPECT_EQ(e2e_world_render_chase(world_, 0, 48, f.data(), f.size(), nullptr),
            E2E_ERR_INVALID_ARG);
}

TEST_F(RenderApi, WithoutCamerasIsBadState) {
  e2e_world_params_t p = camera_params();
  p.cameras = 0;
  reset(p);
  int32_t count = -1;
  ASSERT_EQ(e2e_world_camera_layout(world_, &count, nullptr, nullptr, nullptr), E2E_OK);
  EXPECT_EQ(count, 0);
  EXPECT_EQ(e2e_world_render_begin(world_), E2E_ERR_BAD_STATE);
  EXPECT_TRUE(contains(e2e_last_error(), "params.cameras")) << e2e_last_error();
}

TEST_F(RenderApi, BadCameraSettingsNameTheField) {
  e2e_world_params_t p = camera_params();
  p.cameras = 2;
  EXPECT_EQ(e2e_world_reset(world_, &p), E2E_ERR_INVALID_ARG);
  EXPECT_TRUE(contains(e2e_last_error(), "params.cameras")) << e2e_last_error();
  p = camera_params();
  p.camera_fov_deg = 180;
  EXPECT_EQ(e2e_world_reset(world_, &p), E2E_ERR_INVALID_ARG);
  EXPECT_TRUE(contains(e2e_last_error(), "params.camera_fov_deg")) << e2e_last_error();
  p = camera_params();
  p.camera_width = 0;
  EXPECT_EQ(e2e_world_reset(world_, &p), E2E_ERR_INVALID_ARG);
  EXPECT_TRUE(contains(e2e_last_error(), "params.camera_width")) << e2e_last_error();
}

TEST_F(RenderApi, MissingEglDeviceIsRenderError) {
  e2e_world_params_t p = camera_params();
  p.egl_device = 999;
  EXPECT_EQ(e2e_world_reset(world_, &p), E2E_ERR_RENDER);
  EXPECT_TRUE(contains(e2e_last_error(), "EGL device 999")) << e2e_last_error();
  EXPECT_EQ(e2e_world_render_begin(world_), E2E_ERR_BAD_STATE);  // no episode
  ASSERT_EQ(setenv("E2E_EGL_DEVICE", "998", 1), 0);
  p.egl_device = -1;
  EXPECT_EQ(e2e_world_reset(world_, &p), E2E_ERR_RENDER);
  EXPECT_TRUE(contains(e2e_last_error(), "E2E_EGL_DEVICE")) << e2e_last_error();
  ASSERT_EQ(unsetenv("E2E_EGL_DEVICE"), 0);
}

TEST(RenderApiMany, StepManyFramesMatchSingleRenders) {
  constexpr size_t kWorlds = 2;
  e2e_world_t* worlds[kWorlds];
  e2e_world_t* twins[kWorlds];
  for (size_t i = 0; i < kWorlds; ++i) {
    ASSERT_EQ(e2e_world_create(&worlds[i]), E2E_OK);
    ASSERT_EQ(e2e_world_create(&twins[i]), E2E_OK);
    const e2e_world_params_t p = camera_params(10 + i);
    ASSERT_EQ(e2e_world_reset(worlds[i], &p), E2E_OK) << e2e_last_error();
    ASSERT_EQ(e2e_world_reset(twins[i], &p), E2E_OK) << e2e_last_error();
  }
  const size_t bytes = 3 * kWidth * kHeight * 3;
  Frame images(kWorlds * bytes);
  e2e_step_many_params_t sp;
  ASSERT_EQ(e2e_step_many_default_params(&sp), E2E_OK);
  sp.threads = 2;
  sp.images = images.data();
  sp.image_bytes = bytes;
  for (int step = 0; step < 3; ++step) {
    ASSERT_EQ(e2e_world_step_many(worlds, nullptr, kWorlds, &sp), E2E_OK) << e2e_last_error();
  }
  for (size_t i = 0; i < kWorlds; ++i) {
    for (int step = 0; step < 3; ++step) {
      ASSERT_EQ(e2e_world_step_expert(twins[i], nullptr, nullptr), E2E_OK);
    }
    Frame f(bytes);
    ASSERT_EQ(e2e_world_render_begin(twins[i]), E2E_OK);
    ASSERT_EQ(e2e_world_render_finish(twins[i], f.data(), f.size(), nullptr), E2E_OK);
    EXPECT_TRUE(std::equal(f.begin(), f.end(), images.begin() + static_cast<long>(i * bytes)))
        << "world " << i;
  }
  sp.image_bytes = bytes - 1;
  EXPECT_EQ(e2e_world_step_many(worlds, nullptr, kWorlds, &sp), E2E_ERR_BUFFER_TOO_SMALL);
  EXPECT_TRUE(contains(e2e_last_error(), "worlds[0]: params.image_bytes")) << e2e_last_error();
  for (size_t i = 0; i < kWorlds; ++i) {
    EXPECT_EQ(e2e_world_destroy(worlds[i]), E2E_OK);
    EXPECT_EQ(e2e_world_destroy(twins[i]), E2E_OK);
  }
}
