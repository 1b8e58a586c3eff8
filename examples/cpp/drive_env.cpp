// A C++ program on core/env directly (no C ABI): one episode in town2 driven by a small
// controller that reads only the observation vector (offset from the route, heading, speed, the
// red light), beside the expert's label for every state it reaches; with --camera it also renders
// the centre camera each step, as a model driver would get it.
//   build/examples/example_drive_env [--town town2] [--steps 600] [--vehicles 0] [--camera]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "core/env/env.hpp"

namespace {

using namespace e2e;

// Proportional keeping to the route's centre line (which turns at junctions where the lane would
// not) at 25 km/h, braking for a red light within 15 m.
world::VehicleControl controller(const float* obs) {
  const auto at = [&](int i) { return static_cast<double>(obs[i]); };
  const double route_lateral_m = 2.0 * at(env::kObsRouteLateral);
  const double heading_sin = at(env::kObsHeading);
  const double speed_kmh = 100.0 * at(env::kObsSpeed);
  const bool red = at(env::kObsLight + 3) > 0.5 && 60.0 * at(env::kObsLightDistance) < 15.0;
  world::VehicleControl c;
  c.steer = std::clamp(0.5 * route_lateral_m + 1.5 * heading_sin, -1.0, 1.0);  // + steers right
  if (red) {
    c.brake = 1.0;
  } else {
    c.throttle = std::clamp(0.1 * (25.0 - speed_kmh), 0.0, 0.7);
  }
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  std::string town = "town2";
  int steps = 600, vehicles = 0;
  bool camera = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--town" && i + 1 < argc) {
      town = argv[++i];
    } else if (a == "--steps" && i + 1 < argc) {
      steps = std::atoi(argv[++i]);
    } else if (a == "--vehicles" && i + 1 < argc) {
      vehicles = std::atoi(argv[++i]);
    } else if (a == "--camera") {
      camera = true;
    } else {
      std::fprintf(stderr, "usage: %s [--town T] [--steps N] [--vehicles N] [--camera]\n", argv[0]);
      return 2;
    }
  }
  try {
    env::EnvConfig config;
    config.episode.town = town;
    config.episode.vehicles = vehicles;
    config.episode.seed = 1;
    if (camera) config.cameras = env::paper_cameras(1);
    env::Env e;
    e.reset(config);
    std::vector<float> obs(env::kObservationSize);
    std::vector<std::uint8_t> frame(e.cameras().frame_bytes());
    double steer_gap = 0;
    int n = 0;
    for (; n < steps && !e.done(); ++n) {
      e.observe(obs);
      if (camera) e.cameras().render(e.world(), frame);  // a model driver's input
      const world::VehicleControl c = controller(obs.data());
      steer_gap += std::abs(c.steer - e.expert_decision().expert.steer);
      e.step(c);
    }
    const world::Measurements& m = e.world().measurements();
    std::printf(
        "{\"town\": \"%s\", \"steps\": %d, \"status\": \"%s\", \"route_progress\": %.4f, "
        "\"return\": %.2f, \"infractions\": %zu, \"mean_steer_gap_to_expert\": %.4f, "
        "\"camera_bytes\": %zu}\n",
        town.c_str(), n, world::episode_status_name(e.world().status()), m.route_progress,
        e.episode_return(), e.world().events().size(), n ? steer_gap / n : 0.0, frame.size());
    return 0;
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "drive_env: %s\n", ex.what());
    return 1;
  }
}
