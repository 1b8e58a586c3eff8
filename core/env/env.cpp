#include "core/env/env.hpp"

#include <cmath>
#include <string>

#include "core/base/error.hpp"
#include "core/base/seeded_random.hpp"

namespace e2e::env {
namespace {

double penalty(const RewardPenalties& p, world::Severity s) {
  switch (s) {
    case world::Severity::kMinor:
      return p.minor;
    case world::Severity::kModerate:
      return p.moderate;
    case world::Severity::kSevere:
      return p.severe;
    case world::Severity::kCatastrophic:
      return p.catastrophic;
    case world::Severity::kNone:
      break;
  }
  return 0.0;
}

void check_penalty(double v, const char* name) {
  require(std::isfinite(v) && v >= 0, std::string("the ") + name +
                                          " penalty must be finite and not negative, got " +
                                          std::to_string(v));
}

}  // namespace

std::uint64_t next_episode_seed(std::uint64_t seed) {
  return SeededRandom(seed).next();
}

void Env::reset(const EnvConfig& config) {
  check_penalty(config.penalties.minor, "minor");
  check_penalty(config.penalties.moderate, "moderate");
  check_penalty(config.penalties.severe, "severe");
  check_penalty(config.penalties.catastrophic, "catastrophic");
  has_episode_ = false;
  expert_.reset();
  decision_.reset();
  expert_.emplace(config.autopilot, config.noise);
  world_.reset(config.episode);
  expert_->reset(world_, config.expert_seed.value_or(config.episode.seed));
  cameras_.sync(world_, config.cameras);
  config_ = config;
  reward_ = 0;
  episode_return_ = 0;
  progress_m_ = world_.measurements().route_progress_m;
  events_seen_ = world_.events().size();
  has_episode_ = true;
}

void Env::require_episode() const {
  if (!has_episode_)
    fail(ErrorCode::kBadState,
         "the env has no episode: reset it first (or again, after a failed reset)");
}

void Env::require_running() const {
  require_episode();
  if (world_.done()) {
    fail(ErrorCode::kBadState, std::string("the episode is over (") +
                                   world::episode_status_name(world_.status()) + "); reset it");
  }
}

const agents::ExpertStep& Env::expert_decision() {
  require_running();
  if (!decision_) decision_ = expert_->decide(world_);
  return *decision_;
}

void Env::step(const world::VehicleControl& control) {
  expert_decision();  // the expert follows the car while the caller drives
  world_.step(control);
  decision_.reset();
  account_step();
}

agents::ExpertStep Env::step_expert() {
  const agents::ExpertStep s = expert_decision();
  world_.step(s.applied);
  decision_.reset();
  account_step();
  return s;
}

// After a step: progress gained minus the penalties of the events it added.
void Env::account_step() {
  const double progress = world_.measurements().route_progress_m;
  double r = progress - progress_m_;
  progress_m_ = progress;
  const auto& events = world_.events();
  for (; events_seen_ < events.size(); ++events_seen_) {
    r -= penalty(config_.penalties, events[events_seen_].severity);
  }
  reward_ = r;
  episode_return_ += r;
}

void Env::observe(std::span<float> out) const {
  require_episode();
  write_observation(world_, out);
}

bool Env::done() const {
  return has_episode_ && world_.done();
}

bool Env::truncated() const {
  return done() && world_.status() == world::EpisodeStatus::kTimeLimit;
}

}  // namespace e2e::env
