#include "core/data/campaign.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "core/agents/model_driver.hpp"
#include "core/base/atomic_file.hpp"
#include "core/base/error.hpp"
#include "core/base/file_read.hpp"
#include "core/data/episode_collector.hpp"
#include "core/data/episode_meta.hpp"
#include "core/data/json_text.hpp"
#include "core/data/recording_layout.hpp"

namespace e2e::data {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Frames a PNG job queue may hold per camera and worker before submit() waits.
constexpr std::size_t kPendingPerWorker = 24;

int resolve_jobs(int jobs) {
  if (jobs > 0) return jobs;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

// Checks or writes campaign.json; deletes stale temporaries; returns how many it deleted.
int prepare_folder(const CampaignConfig& config) {
  std::error_code ec;
  fs::create_directories(config.out, ec);
  if (ec) fail(ErrorCode::kIo, config.out + ": cannot create the folder: " + ec.message());
  const std::string identity = campaign_identity_json(config);
  const std::string path = (fs::path(config.out) / kCampaignFile).string();
  if (fs::exists(path)) {
    if (read_file(path) != identity)
      fail(ErrorCode::kInvalidArg,
           path + ": the folder holds a campaign with other settings (" + read_file(path) +
               "); rerun with the same settings to resume it, or use another folder");
  } else {
    write_file_atomic(path, identity);
  }
  int removed = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(config.out)) {
    if (e.is_directory() && e.path().filename().string().starts_with(kTempPrefix)) {
      fs::remove_all(e.path(), ec);
      ++removed;
    }
  }
  return removed;
}

// Frames of every complete episode already in the folder, by index.
std::map<int, std::int64_t> complete_episodes(const CampaignConfig& config) {
  std::map<int, std::int64_t> out;
  for (const fs::directory_entry& e : fs::directory_iterator(config.out)) {
    const std::string name = e.path().filename().string();
    int index = -1;
    if (!e.is_directory() || std::sscanf(name.c_str(), "ep%d", &index) != 1 ||
        episode_name(index) != name)
      continue;
    const fs::path meta = e.path() / kMetaFile;
    if (fs::exists(meta)) out[index] = read_meta(meta.string()).frames;
  }
  return out;
}

std::string rate_message(std::int64_t fresh, std::int64_t left, double elapsed, int episode,
                         int episodes) {
  const double rate = elapsed > 0 ? static_cast<double>(fresh) / elapsed : 0;
  std::array<char, 96> buf{};
  if (rate > 0)
    std::snprintf(buf.data(), buf.size(), "%.1f obs/s, ETA %.0f s, episode %d/%d", rate,
                  static_cast<double>(left) / rate, episode, episodes);
  else
    std::snprintf(buf.data(), buf.size(), "starting, episode %d/%d", episode, episodes);
  return buf.data();
}

class RoundRunner {
 public:
  RoundRunner(const CampaignConfig& config, int jobs, PngWriteQueue& writer,
              const ProgressFn& progress, Clock::time_point start)
      : config_(config), jobs_(jobs), writer_(writer), progress_(progress), start_(start) {}

  // Records the planned episodes; returns the frames each recorded, by index.
  std::map<int, std::int64_t> run(const std::vector<EpisodePlan>& plans, std::int64_t done_before,
                                  std::int64_t fresh_before, int episodes_before) {
    next_ = 0;
    std::map<int, std::int64_t> recorded;
    std::vector<std::thread> workers;
    const int n = std::min<int>(jobs_, static_cast<int>(plans.size()));
    try {
      for (int w = 0; w < n; ++w) workers.emplace_back([&] { work(plans, recorded); });
      const int total_episodes = episodes_before + static_cast<int>(plans.size());
      std::unique_lock lock(mutex_);
      while (finished_workers_ < n) {
        changed_.wait_for(lock, std::chrono::milliseconds(250));
        const int episodes_done = episodes_before + static_cast<int>(recorded.size());
        lock.unlock();  // the callback may take its time; the workers go on meanwhile
        report(done_before, fresh_before, episodes_done, total_episodes);
        lock.lock();
      }
    } catch (...) {
      // A thread that cannot start or a failing report: the started workers stop at their next
      // frame and are joined before the error leaves (a joinable thread's destructor would end
      // the process).
      stop_ = true;
      for (std::thread& t : workers)
        if (t.joinable()) t.join();
      finished_workers_ = 0;
      frames_ = 0;
      throw;
    }
    for (std::thread& t : workers) t.join();
    finished_workers_ = 0;
    frames_ = 0;
    if (error_) std::rethrow_exception(error_);
    if (cancelled_) fail(ErrorCode::kBadState, "cancelled");
    return recorded;
  }

 private:
  void report(std::int64_t done_before, std::int64_t fresh_before, int episode, int episodes) {
    if (!progress_ || cancelled_) return;
    const std::int64_t fresh = fresh_before + frames_.load();
    const std::int64_t done = std::min(done_before + frames_.load(), config_.observations);
    Progress p;
    p.stage = "collect";
    p.done = static_cast<std::uint64_t>(done);
    p.total = static_cast<std::uint64_t>(config_.observations);
    p.elapsed_s = std::chrono::duration<double>(Clock::now() - start_).count();
    p.message = rate_message(fresh, config_.observations - done, p.elapsed_s, episode, episodes);
    if (!progress_(p)) {
      cancelled_ = true;
      stop_ = true;
    }
  }

  void work(const std::vector<EpisodePlan>& plans, std::map<int, std::int64_t>& recorded) {
    try {
      EpisodeCollector collector(config_, writer_);
      while (!stop_) {
        const std::size_t i = next_.fetch_add(1);
        if (i >= plans.size()) break;
        const EpisodeOutcome outcome = collector.record(plans[i], stop_, frames_);
        if (!outcome.complete) {
          frames_.fetch_sub(outcome.frames);  // the abandoned episode left nothing on disk
          break;
        }
        std::lock_guard lock(mutex_);
        recorded[plans[i].index] = outcome.frames;
      }
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!error_) error_ = std::current_exception();
      stop_ = true;
    }
    std::lock_guard lock(mutex_);
    ++finished_workers_;
    changed_.notify_all();
  }

  const CampaignConfig& config_;
  int jobs_;
  PngWriteQueue& writer_;
  const ProgressFn& progress_;
  Clock::time_point start_;
  std::atomic<std::size_t> next_{0};
  std::atomic<std::int64_t> frames_{0};
  std::atomic<bool> stop_{false};
  bool cancelled_ = false;
  std::mutex mutex_;
  std::condition_variable changed_;
  int finished_workers_ = 0;
  std::exception_ptr error_;
};

// A learner that cannot drive from the recorded centre camera is an error before any episode.
void check_learner(const CampaignConfig& config) {
  if (config.learner.empty()) return;
  const agents::ModelDriver driver = agents::ModelDriver::from_checkpoint(config.learner);
  for (const render::CameraSpec& c : render::paper_camera_rig()) {
    if (c.name != "center") continue;
    if (driver.frame_width() != c.width || driver.frame_height() != c.height ||
        driver.frame_channels() != 3)
      fail(ErrorCode::kInvalidArg,
           "collect: learner " + config.learner + " takes " + std::to_string(driver.frame_width()) +
               " x " + std::to_string(driver.frame_height()) + " x " +
               std::to_string(driver.frame_channels()) + " images, the centre camera gives " +
               std::to_string(c.width) + " x " + std::to_string(c.height) + " x 3");
  }
}

}  // namespace

CampaignResult run_campaign(const CampaignConfig& config, const ProgressFn& progress) {
  validate_campaign(config);
  check_learner(config);
  const Clock::time_point start = Clock::now();
  CampaignResult result;
  result.removed_temporaries = prepare_folder(config);
  const std::map<int, std::int64_t> existing = complete_episodes(config);
  result.kept_episodes = static_cast<int>(existing.size());

  const int jobs = resolve_jobs(config.jobs);
  const int png_threads = config.png_threads > 0 ? config.png_threads : jobs;
  PngWriteQueue writer(png_threads, config.png_compression,
                       kPendingPerWorker * 3 * static_cast<std::size_t>(jobs));
  RoundRunner runner(config, jobs, writer, progress, start);

  std::map<int, std::int64_t> frames = existing;
  int next_index = 0;
  std::int64_t have = 0;
  while (have < config.observations) {
    const std::int64_t shortfall = config.observations - have;
    const std::int64_t per = config.episode_frames;
    const std::int64_t count = (shortfall + per - 1) / per;
    std::vector<EpisodePlan> missing;
    std::int64_t planned_done = have;
    for (std::int64_t k = 0; k < count; ++k) {
      const int index = next_index + static_cast<int>(k);
      const std::int64_t budget = k + 1 < count ? per : shortfall - per * (count - 1);
      const auto found = frames.find(index);
      if (found != frames.end())
        planned_done += found->second;
      else
        missing.push_back(plan_episode(config, index, budget));
    }
    if (!missing.empty()) {
      const std::map<int, std::int64_t> recorded = runner.run(
          missing, planned_done, result.recorded_observations, static_cast<int>(frames.size()));
      for (const auto& [index, n] : recorded) {
        frames[index] = n;
        result.recorded_observations += n;
        ++result.recorded_episodes;
      }
    }
    const std::int64_t before = have;
    for (std::int64_t k = 0; k < count; ++k) have += frames.at(next_index + static_cast<int>(k));
    next_index += static_cast<int>(count);
    // Further rounds would plan the same kind of episodes again; none would ever get anywhere.
    if (have == before)
      fail(ErrorCode::kBadState, "collect: " + std::to_string(count) +
                                     " episodes ended before their first frame (town " +
                                     config.town + "); no observations can be recorded");
  }
  for (const auto& [index, n] : frames) {
    if (index >= next_index) continue;
    ++result.episodes;
    result.observations += n;
  }
  result.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  result.observations_per_s =
      result.elapsed_s > 0 ? static_cast<double>(result.recorded_observations) / result.elapsed_s
                           : 0;
  if (progress) {
    Progress p;
    p.stage = "collect";
    p.done = p.total = static_cast<std::uint64_t>(config.observations);
    p.elapsed_s = result.elapsed_s;
    p.message = rate_message(result.recorded_observations, 0, result.elapsed_s, result.episodes,
                             result.episodes);
    progress(p);
  }
  return result;
}

std::string campaign_result_json(const CampaignResult& r) {
  return JsonObject()
      .add("episodes", r.episodes)
      .add("observations", r.observations)
      .add("recorded_episodes", r.recorded_episodes)
      .add("recorded_observations", r.recorded_observations)
      .add("kept_episodes", r.kept_episodes)
      .add("removed_temporaries", r.removed_temporaries)
      .add("elapsed_s", r.elapsed_s)
      .add("obs_per_s", r.observations_per_s)
      .str();
}

}  // namespace e2e::data
