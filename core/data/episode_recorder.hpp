#pragma once
// Writes one episode so that it appears whole or not at all: frames go to DIR/.tmp-<name>/ (PNGs
// through the shared write queue, the log in memory); commit() waits for the images, writes
// log.csv and then meta.json, and renames the folder to DIR/<name>. A recorder destroyed without
// commit() (cancel, error) removes its temporary folder; one killed with the process leaves it for
// the next run of the campaign to delete.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/data/episode_meta.hpp"
#include "core/data/log_row.hpp"
#include "core/data/png_write_queue.hpp"

namespace e2e::data {

class EpisodeRecorder {
 public:
  EpisodeRecorder(const std::string& root, const std::string& name,
                  const std::vector<render::CameraSpec>& cameras, PngWriteQueue& writer);
  ~EpisodeRecorder();
  EpisodeRecorder(const EpisodeRecorder&) = delete;
  EpisodeRecorder& operator=(const EpisodeRecorder&) = delete;

  // images: one RGB image per camera, in the rig's order.
  void add_frame(const LogRow& row, std::span<const std::span<std::uint8_t>> images);
  std::int64_t frames() const { return frames_; }
  // meta.frames is set here. Returns the final folder.
  std::string commit(EpisodeMeta meta);

 private:
  std::string root_, name_, temp_;
  std::vector<render::CameraSpec> cameras_;
  PngWriteQueue& writer_;
  std::shared_ptr<PngWriteQueue::Group> group_;
  std::string log_;
  std::int64_t frames_ = 0;
  bool committed_ = false;
};

}  // namespace e2e::data
