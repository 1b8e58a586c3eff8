#include "core/data/episode_collector.hpp"

#include <cmath>
#include <optional>
#include <span>

#include "core/base/seeded_random.hpp"
#include "core/data/episode_recorder.hpp"

namespace e2e::data {
namespace {

// A disturbed start counts as recovered once the car is back near its lane centre and heading.
constexpr double kRecoveredOffsetM = 0.3;
constexpr double kRecoveredHeadingRad = 5.0 * 3.14159265358979323846 / 180.0;

const char* end_name(const world::World& w, bool budget_reached) {
  if (!w.done() && budget_reached) return "frame_budget";
  return world::episode_status_name(w.status());
}

LogRow log_row(const world::Measurements& m, const world::World& w, const agents::ExpertStep& step,
               bool recovering) {
  LogRow r;
  r.frame = static_cast<std::int64_t>(m.step);
  r.time_s = m.time_s;
  r.town = w.config().town;
  r.weather = w.config().weather;
  r.steer = step.expert.steer;
  r.throttle = step.expert.throttle;
  r.brake = step.expert.brake;
  r.speed_kmh = m.speed_kmh;
  r.speed_limit_kmh = m.speed_limit_kmh;
  r.traffic_light = static_cast<int>(m.light);
  r.hlc = static_cast<int>(m.command);
  r.noise_active = step.noisy;
  r.recovery = recovering;
  r.x = m.pose.position.x;
  r.y = m.pose.position.y;
  r.yaw = m.pose.yaw;
  r.lane_offset_m = m.lane_offset_m;
  r.route_progress = m.route_progress;
  r.light_distance_m = m.light_index >= 0 ? m.light_distance_m : -1.0;
  return r;
}

}  // namespace

EpisodeCollector::EpisodeCollector(const CampaignConfig& config, PngWriteQueue& writer)
    : config_(config), writer_(writer) {}

EpisodeCollector::~EpisodeCollector() = default;

EpisodeOutcome EpisodeCollector::record(const EpisodePlan& plan, const std::atomic<bool>& stop,
                                        std::atomic<std::int64_t>& counter) {
  env::EnvConfig setup;
  setup.episode = plan.episode;
  setup.autopilot.decisive_stop = !config_.smooth_stops;
  setup.noise.enabled = plan.noise;
  setup.expert_seed = plan.episode.seed ^ 0x6E6F697365ull;
  setup.cameras = env::paper_cameras(3);
  if (config_.shadow_map_size >= 0) setup.cameras.shadow_map_size = config_.shadow_map_size;
  env_.reset(setup);
  env::Cameras& cameras = env_.cameras();
  const world::World& world = env_.world();
  if (frame_.size() != cameras.frame_bytes()) {
    frame_.assign(cameras.frame_bytes(), 0);
    spans_.clear();
    std::size_t at = 0;
    for (std::size_t c = 0; c < cameras.rig().size(); ++c) {
      spans_.emplace_back(frame_.data() + at, cameras.image_bytes(c));
      at += cameras.image_bytes(c);
    }
  }

  EpisodeRecorder recorder(config_.out, plan.name, cameras.rig(), writer_);
  if (!config_.learner.empty() && !learner_) {
    agents::ModelDriverOptions options;
    options.sequence_interval = config_.learner_sequence_interval;
    options.brake_threshold = config_.learner_brake_threshold;
    learner_ = std::make_unique<agents::ModelDriver>(
        agents::ModelDriver::from_checkpoint(config_.learner, options));
  }
  if (learner_) learner_->reset();
  std::size_t centre = 0;
  for (std::size_t c = 0; c < cameras.rig().size(); ++c)
    if (cameras.rig()[c].name == "center") centre = c;
  // Who drives each step under a learner: its own stream, so that the expert's noise and the
  // world do not depend on it.
  SeededRandom mix(plan.episode.seed ^ 0x646167676572ull);

  // Two frames are in flight: frame k is begun, the world computes step k while the rasteriser
  // draws, frame k + 1 is begun, and only then is frame k read back and handed to the recorder.
  std::optional<LogRow> in_flight;
  const auto land = [&] {
    cameras.finish(frame_);
    recorder.add_frame(*in_flight, spans_);
    in_flight.reset();
    counter.fetch_add(1, std::memory_order_relaxed);
  };
  bool recovering = plan.recovery;
  bool stopped = false;
  std::int64_t learner_steps = 0;
  std::uint64_t step = 0;
  while (!world.done() && recorder.frames() + (in_flight ? 1 : 0) < plan.frame_budget) {
    if (stop.load(std::memory_order_relaxed)) {
      stopped = true;
      break;
    }
    const world::Measurements m = world.measurements();
    if (recovering && m.on_lane && std::abs(m.lane_offset_m) < kRecoveredOffsetM &&
        std::abs(m.heading_error_rad) < kRecoveredHeadingRad)
      recovering = false;
    const bool recorded = step % static_cast<std::uint64_t>(config_.frame_stride) == 0;
    if (learner_) {
      // The learner needs this step's frame before it acts: render it now.
      cameras.render(world, frame_);
      agents::ExpertStep s = env_.expert_decision();
      const world::VehicleControl learned = learner_->drive(spans_[centre], m);
      const bool expert_drives = mix.unit() < config_.expert_share;
      if (expert_drives) {
        env_.step_expert();
      } else {
        env_.step(learned);
        ++learner_steps;
        s.noisy = false;  // the expert's noise was not applied
      }
      if (recorded) {
        recorder.add_frame(log_row(m, world, s, recovering), spans_);
        counter.fetch_add(1, std::memory_order_relaxed);
      }
    } else if (recorded) {
      cameras.begin(world);
      const agents::ExpertStep s = env_.step_expert();
      if (in_flight) land();
      in_flight = log_row(m, world, s, recovering);
    } else {
      env_.step_expert();
    }
    ++step;
  }
  if (in_flight) land();  // also when stopping: the cameras must have no frame left in flight
  if (stopped) return {false, recorder.frames()};

  EpisodeMeta meta;
  meta.seed = plan.episode.seed;
  meta.campaign_seed = config_.seed;
  meta.index = plan.index;
  meta.town = plan.episode.town;
  meta.weather = plan.episode.weather;
  meta.vehicles = plan.episode.vehicles;
  meta.noise = plan.noise;
  meta.recovery = plan.recovery ? "random" : "none";
  meta.frame_stride = config_.frame_stride;
  meta.control_dt = plan.episode.control_dt;
  meta.cameras = cameras.rig();
  meta.software_version = config_.software_version;
  meta.end = end_name(world, recorder.frames() >= plan.frame_budget);
  if (learner_)
    meta.learner_share =
        step > 0 ? static_cast<double>(learner_steps) / static_cast<double>(step) : 0.0;
  recorder.commit(meta);
  return {true, recorder.frames()};
}

}  // namespace e2e::data
