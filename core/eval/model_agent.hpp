#pragma once
// A trained model as a benchmark agent: each step it renders the ego's centre camera (the
// paper's rig: 2.0 m forward, 1.4 m up, 300 x 180, 90 degrees; only that camera) in the
// episode's weather and hands the frame and the measurements to a ModelDriver.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/agents/model_driver.hpp"
#include "core/env/cameras.hpp"
#include "core/eval/driving_agent.hpp"
#include "core/render/camera_rig.hpp"

namespace e2e::eval {

// The centre camera of the paper's rig (render::paper_camera_rig()).
render::CameraSpec centre_camera();

class ModelAgent final : public DrivingAgent {
 public:
  // Error(kInvalidArg) when the model's image input is not the camera's size, saying both.
  explicit ModelAgent(agents::ModelDriver driver, render::CameraSpec camera = centre_camera());
  ~ModelAgent() override;
  // The checkpoint's model; errors name the path.
  static std::unique_ptr<ModelAgent> from_checkpoint(const std::string& path,
                                                     const agents::ModelDriverOptions& options);

  // Makes its camera render the world's town (built on first use and again for another town) in
  // the episode's weather, and clears the driver's frame history.
  void reset(const world::World& world, std::uint64_t seed) override;
  world::VehicleControl act(const world::World& world) override;
  CameraFrame camera() const override;

  const agents::ModelDriver& driver() const { return driver_; }

 private:
  agents::ModelDriver driver_;
  render::CameraSpec camera_;
  env::Cameras cameras_;
  std::vector<std::uint8_t> image_;
  bool seen_ = false;  // image_ holds a frame of this episode
};

}  // namespace e2e::eval
