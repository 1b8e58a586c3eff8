#pragma once
// PNG encoding and writing on background threads, so that a collection worker goes on simulating
// and rendering while its previous frames are compressed. Jobs belong to a group (one episode);
// wait(group) returns once all of that group's files are on disk and reports the first failure.
// The queue is bounded: submit() blocks while it is full, which keeps memory flat when the disks or
// the encoders fall behind the simulation.
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <vector>

namespace e2e::data {

class PngWriteQueue {
 public:
  struct Group;

  // threads >= 1; compression 0..9, png_encoder.hpp's levels (1, kDefaultPngLevel, the
  // campaigns' default, is the fastest).
  PngWriteQueue(int threads, int compression, std::size_t max_pending);
  ~PngWriteQueue();
  PngWriteQueue(const PngWriteQueue&) = delete;
  PngWriteQueue& operator=(const PngWriteQueue&) = delete;

  std::shared_ptr<Group> new_group();
  // Copies the RGB image (height x width x 3) and queues it for `path`.
  void submit(const std::shared_ptr<Group>& group, std::string path,
              std::span<const std::uint8_t> rgb, int width, int height);
  // Blocks until every job of the group is written; Error(kIo) naming the first file that failed.
  void wait(const std::shared_ptr<Group>& group);

 private:
  struct Job {
    std::shared_ptr<Group> group;
    std::string path;
    std::vector<std::uint8_t> rgb;
    int width = 0, height = 0;
  };
  void run();
  void write(Job& job);
  void stop_and_join();

  int compression_;
  std::size_t max_pending_;
  std::mutex mutex_;
  std::condition_variable has_job_, has_room_, job_done_;
  std::deque<Job> jobs_;
  std::vector<std::vector<std::uint8_t>> spare_buffers_;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace e2e::data
