#include "core/data/episode_collector.hpp"

#include <cmath>
#include <optional>
#include <span>

#include "core/agents/expert_driver.hpp"
#include "core/data/episode_recorder.hpp"
#include "core/map/seeded_random.hpp"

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
  world_.reset(plan.episode);
  if (!renderer_) {
    render::RendererOptions options;
    if (config_.shadow_map_size >= 0) options.shadow_map_size = config_.shadow_map_size;
    renderer_ = std::make_unique<render::Renderer>(world_.network(), world_.scene(), options);
    for (std::size_t c = 0; c < renderer_->cameras().size(); ++c)
      images_.emplace_back(renderer_->image_bytes(c));
  }
  renderer_->set_weather(world_.weather());

  agents::NoiseParams noise;
  noise.enabled = plan.noise;
  agents::AutopilotParams autopilot;
  autopilot.decisive_stop = !config_.smooth_stops;
  agents::ExpertDriver expert(autopilot, noise);
  expert.reset(world_, plan.episode.seed ^ 0x6E6F697365ull);

  std::vector<std::span<std::uint8_t>> spans;
  for (auto& image : images_) spans.emplace_back(image);
  EpisodeRecorder recorder(config_.out, plan.name, renderer_->cameras(), writer_);
  if (!config_.learner.empty() && !learner_) {
    agents::ModelDriverOptions options;
    options.sequence_interval = config_.learner_sequence_interval;
    options.brake_threshold = config_.learner_brake_threshold;
    learner_ = std::make_unique<agents::ModelDriver>(
        agents::ModelDriver::from_checkpoint(config_.learner, options));
  }
  if (learner_) learner_->reset();
  std::size_t centre = 0;
  for (std::size_t c = 0; c < renderer_->cameras().size(); ++c)
    if (renderer_->cameras()[c].name == "center") centre = c;
  // Who drives each step under a learner: its own stream, so that the expert's noise and the
  // world do not depend on it.
  map::SeededRandom mix(plan.episode.seed ^ 0x646167676572ull);

  // Two frames are in flight: frame k is begun, the world computes step k while the rasteriser
  // draws, frame k + 1 is begun, and only then is frame k read back and handed to the recorder.
  std::optional<LogRow> in_flight;
  const auto land = [&] {
    renderer_->finish_frame(spans);
    recorder.add_frame(*in_flight, spans);
    in_flight.reset();
    counter.fetch_add(1, std::memory_order_relaxed);
  };
  bool recovering = plan.recovery;
  bool stopped = false;
  std::int64_t learner_steps = 0;
  std::uint64_t step = 0;
  while (!world_.done() && recorder.frames() + (in_flight ? 1 : 0) < plan.frame_budget) {
    if (stop.load(std::memory_order_relaxed)) {
      stopped = true;
      break;
    }
    const world::Measurements m = world_.measurements();
    if (recovering && m.on_lane && std::abs(m.lane_offset_m) < kRecoveredOffsetM &&
        std::abs(m.heading_error_rad) < kRecoveredHeadingRad)
      recovering = false;
    const bool recorded = step % static_cast<std::uint64_t>(config_.frame_stride) == 0;
    if (learner_) {
      // The learner needs this step's frame before it acts: render it now.
      world_.snapshot(snapshot_);
      renderer_->begin_frame(snapshot_);
      renderer_->finish_frame(spans);
      agents::ExpertStep s = expert.decide(world_);
      const world::VehicleControl learned = learner_->drive(spans[centre], m);
      const bool expert_drives = mix.unit() < config_.expert_share;
      world_.step(expert_drives ? s.applied : learned);
      if (!expert_drives) ++learner_steps;
      if (!expert_drives) s.noisy = false;  // the expert's noise was not applied
      if (recorded) {
        recorder.add_frame(log_row(m, world_, s, recovering), spans);
        counter.fetch_add(1, std::memory_order_relaxed);
      }
    } else if (recorded) {
      world_.snapshot(snapshot_);
      renderer_->begin_frame(snapshot_);
      const agents::ExpertStep s = expert.step(world_);
      if (in_flight) land();
      in_flight = log_row(m, world_, s, recovering);
    } else {
      expert.step(world_);
    }
    ++step;
  }
  if (in_flight) land();  // also when stopping: the renderer must have no frame left in flight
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
  meta.cameras = renderer_->cameras();
  meta.software_version = config_.software_version;
  meta.end = end_name(world_, recorder.frames() >= plan.frame_budget);
  if (learner_)
    meta.learner_share =
        step > 0 ? static_cast<double>(learner_steps) / static_cast<double>(step) : 0.0;
  recorder.commit(meta);
  return {true, recorder.frames()};
}

}  // namespace e2e::data
